// The inner loop of the hairy brush: what the bristles passing over one pixel lay there.
// Bristles are kept as arrays (one per property) so the loop can take four at a time.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tsun {

// A stroke's bristles, sorted by `across`, each array padded with kLanes inert bristles
// (share 0) past `count`, so four can always be read.
struct BristleArrays {
  static constexpr size_t kLanes = 4;
  size_t count = 0;
  std::vector<float> across;      // unit ellipse, normalised so the outermost is +-1
  std::vector<float> along;       // unit ellipse, along the motion
  std::vector<float> share;       // 1 / the number of bristles on this one's track
  std::vector<float> tip_offset;  // f = tip_offset + tip_scale * tip_across (eq. 5.6)
  std::vector<float> tip_across;
  std::vector<float> concentration;  // ink held at the start of the stroke
  std::vector<float> ink_use;        // ink lost per pixel of path (lambda1)
  std::vector<int32_t> dry_offset;   // start of its row of dry-out values

  void resize(size_t n);  // count = n, arrays padded
};

// What one pixel of a stroke needs to weigh the bristles.
struct PixelBrush {
  float v;              // signed distance across the motion, pixels
  float track_scale;    // Be: pixels from the centre to the outermost track
  float inv_footprint;  // 1 / bristle footprint radius
  float s;              // arc length at the pixel's nearest point of the path: its place
  float short_axis;     // A
  float length;         // of the whole path
  float pressure, inv_pressure;
  float tip_scale, edge;  // f's scale; how sharply a bristle lifts at the contact edge
  const uint8_t* dry;     // the dry-out rows: per pixel of path (read at s), 0 wet to 255 dry
  int dry_last;           // last index a row may be read at, less one
};

struct BristleSums {
  float cover = 0;  // footprints of the bristles passing over the pixel
  float ink = 0;    // their laid ink: footprint * contact * pressure weight * load * not dry
  float water = 0;  // the same without the ink load
};

// Bristles [i0, i1), four at a time. Each weighs its ink by eq. 5.6: f, its distance from the
// brush tip over the farthest edge's, gives W = (f / P)(P - 1) + 1 while f < P; at f >= P it does
// not touch the paper (it lifts over `edge`'s width around f = P, so the stroke, 2BP wide, has
// a smooth edge).
BristleSums sum_bristles(const BristleArrays& b, size_t i0, size_t i1, const PixelBrush& px);

// The same, one bristle at a time: the definition the fast one is tested against.
BristleSums sum_bristles_reference(const BristleArrays& b, size_t i0, size_t i1,
                                   const PixelBrush& px);

}  // namespace tsun
