// How a frame reads as a painting, in numbers (issue 14's goals): ink against distance, the ink's
// range, texture following the light, how much of the frame the terrain fills. Measured from the
// EXR tsun writes, so the tests and `tsun_look` (tools/) read the same file a compositor would.
// "terrain" = pixels with finite depth.Z; "ink" = min(ink.Y, 1).
#pragma once
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace tsun::look {

struct Frame {
  int width = 0, height = 0;
  std::vector<float> ink, depth, luminance;
  std::map<std::string, std::vector<float>> layers;  // every ink layer, by name (outline, ...)
};

inline Frame read_frame(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  Frame f;
  f.width = spec.width, f.height = spec.height;
  auto channel = [&](int c) {
    std::vector<float> v(size_t(spec.width) * spec.height);
    for (size_t i = 0; i < v.size(); ++i) v[i] = all[i * spec.nchannels + c];
    return v;
  };
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& n = spec.channelnames[c];
    if (n == "ink.Y") f.ink = channel(c);
    else if (n == "depth.Z") f.depth = channel(c);
    else if (n == "luminance.Y") f.luminance = channel(c);
    else if (n.size() > 2 && n.substr(n.size() - 2) == ".Y" && n != "water.Y")
      f.layers[n.substr(0, n.size() - 2)] = channel(c);
  }
  if (f.ink.empty() || f.depth.empty() || f.luminance.empty())
    throw std::runtime_error(path + " lacks ink.Y, depth.Z or luminance.Y");
  return f;
}

// The q-quantile (0..1) of `v` (copied).
inline double quantile(std::vector<float> v, double q) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

inline double mean_of(const std::vector<float>& v, const std::vector<size_t>& at) {
  double s = 0;
  for (size_t i : at) s += std::min(v[i], 1.0f);
  return at.empty() ? 0 : s / double(at.size());
}

// The styles whose marks are texture (not the outline, not the boneless wash).
inline bool is_texture(const std::string& layer) {
  return layer != "outline" && layer != "boneless";
}

struct Metrics {
  double terrain_fill = 0;         // share of the frame that is terrain
  double far_to_near = 0;          // mean ink of the farthest 20% / of the nearest 40%
  double far_dark = 0;             // share of the farthest 20% with ink > 0.7
  double ink_p99 = 0;              // 99th percentile of ink over the terrain
  double luminance_p5 = 0;         // 5th percentile of the luminance map over the terrain
  double texture_dark_cover = 0;   // share of the darkest quarter with texture ink > 0.15
  double texture_dark_to_lit = 0;  // mean texture ink, darkest quarter / lightest quarter
  double texture_cover = 0;        // share of the terrain with texture ink > 0.05
  bool has_texture = false;
};

// `ink` is the ink to judge distance and range by (ink.Y, or one layer for a style alone).
inline Metrics measure(const Frame& f, const std::vector<float>* ink = nullptr) {
  if (!ink) ink = &f.ink;
  Metrics m;
  std::vector<size_t> terrain;
  for (size_t i = 0; i < f.depth.size(); ++i)
    if (std::isfinite(f.depth[i])) terrain.push_back(i);
  m.terrain_fill = double(terrain.size()) / double(std::max<size_t>(1, f.depth.size()));
  if (terrain.empty()) return m;

  // Distance: sort the terrain by depth (ties by index, so the split is exact).
  std::vector<size_t> by_depth = terrain;
  std::stable_sort(by_depth.begin(), by_depth.end(),
                   [&](size_t a, size_t b) { return f.depth[a] < f.depth[b]; });
  const size_t n = by_depth.size();
  std::vector<size_t> nearest(by_depth.begin(), by_depth.begin() + long(n * 2 / 5));
  std::vector<size_t> farthest(by_depth.begin() + long(n - n / 5), by_depth.end());
  const double near_mean = mean_of(*ink, nearest), far_mean = mean_of(*ink, farthest);
  m.far_to_near = near_mean > 0 ? far_mean / near_mean : (far_mean > 0 ? INFINITY : 0);
  size_t dark = 0;
  for (size_t i : farthest) dark += (*ink)[i] > 0.7f;
  m.far_dark = farthest.empty() ? 0 : double(dark) / double(farthest.size());

  std::vector<float> inks, lums;
  for (size_t i : terrain) inks.push_back(std::min((*ink)[i], 1.0f)), lums.push_back(f.luminance[i]);
  m.ink_p99 = quantile(inks, 0.99);
  m.luminance_p5 = quantile(lums, 0.05);

  // Texture against light: the darkest and the lightest quarter by luminance.
  std::vector<float> texture(f.ink.size(), 0.0f);
  for (const auto& [name, layer] : f.layers)
    if (is_texture(name)) {
      m.has_texture = true;
      for (size_t i = 0; i < layer.size(); ++i) texture[i] += layer[i];
    }
  std::vector<size_t> by_lum = terrain;
  std::stable_sort(by_lum.begin(), by_lum.end(),
                   [&](size_t a, size_t b) { return f.luminance[a] < f.luminance[b]; });
  std::vector<size_t> darkest(by_lum.begin(), by_lum.begin() + long(n / 4));
  std::vector<size_t> lightest(by_lum.begin() + long(n - n / 4), by_lum.end());
  size_t covered = 0;
  for (size_t i : darkest) covered += texture[i] > 0.15f;
  m.texture_dark_cover = darkest.empty() ? 0 : double(covered) / double(darkest.size());
  const double lit = mean_of(texture, lightest), dk = mean_of(texture, darkest);
  m.texture_dark_to_lit = lit > 0 ? dk / lit : (dk > 0 ? INFINITY : 0);
  size_t any = 0;
  for (size_t i : terrain) any += texture[i] > 0.05f;
  m.texture_cover = double(any) / double(n);
  return m;
}

}  // namespace tsun::look
