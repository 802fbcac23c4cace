// The frame on disk: one single-part scanline OpenEXR with every layer (design: output
// layers), and an optional display-referred preview. Both written atomically.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

class ColourManager;

struct ExrChannel {
  std::string name;     // "R", "ink.Y", "depth.Z" ...
  const float* pixels;  // width * height floats, row-major; or none, for one value everywhere
  float constant = 0;   // that value (A = 1 needs no plane of its own)
};

// Channels made a strip of rows at a time as they are written, rather than held whole: the
// Cryptomatte ranks are 36 floats a pixel, mostly zeros, kept compact until then.
struct ExrChannelGroup {
  std::vector<std::string> names;
  // For each pixel of rows [y0, y1), names.size() floats: pixel (x, y)'s first at
  // out[((y - y0) * width + x) * stride]. Called for disjoint rows from several threads.
  std::function<void(int y0, int y1, float* out, size_t stride)> fill;
};

struct ExrHeader {
  std::string colour_space;  // the working space the RGB is in
  V3f paper_rgb, ink_rgb;    // in the working space
  std::array<float, 8> chromaticities{};
  bool has_camera = true;  // false: no camera matrices (the 2D playgrounds)
  M44d world_to_camera, world_to_ndc;
  int frame = 0;
  std::string scene_hash;
  std::string scene_file;
  std::string compression = "zip:1";    // as OpenImageIO names it: zip:1 is zip at zlib's level 1
  std::vector<std::string> ink_layers;  // the layers that add up to ink.Y (tsun:inkLayers)
  std::vector<std::pair<std::string, std::string>> string_attributes;  // cryptomatte/...
};

void write_exr(const std::string& path, int width, int height,
               const std::vector<ExrChannel>& channels, const ExrHeader& header,
               const std::vector<ExrChannelGroup>& groups = {});

// R, G, B in the working space -> the config's default display and view -> PNG or JPEG
// (by the path's extension), tagged sRGB.
void write_preview(const std::string& path, int width, int height, const float* r, const float* g,
                   const float* b, const ColourManager& colour);
// The same preview's file, made in memory: nothing is written (so it can be made beside the
// EXR's write, and land only once the EXR has). write_preview_file() then writes it.
std::vector<unsigned char> encode_preview(const std::string& path, int width, int height,
                                          const float* r, const float* g, const float* b,
                                          const ColourManager& colour);
void write_preview_file(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace tsun
