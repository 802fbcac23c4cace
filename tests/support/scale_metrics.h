// Whether a frame is the same painting at two resolutions (issue 19's goals): a frame against the
// one twice its size averaged 2x2 down to it. Per ink layer, the ratio of the mean ink; after a
// 3-pixel box blur of both (placement and tone, not grain), the mean absolute difference of ink.Y
// against its mean; and the stroke ids the two frames share, from their CryptoStroke manifests
// (render with --set "output.cryptomatte=[stroke]").
#pragma once
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "look_metrics.h"

namespace tsun::look {

// A w x h image averaged 2x2 down to (w / 2) x (h / 2); an odd last row or column is dropped.
inline std::vector<float> halve(const std::vector<float>& v, int w, int h) {
  const int hw = w / 2, hh = h / 2;
  std::vector<float> out(size_t(hw) * hh);
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < hw; ++x) {
      const size_t i = size_t(2 * y) * w + size_t(2 * x);
      out[size_t(y) * hw + x] = 0.25f * (v[i] + v[i + 1] + v[i + w] + v[i + w + 1]);
    }
  return out;
}

// A 3x3 box blur, the window clipped at the edges (its mean over the pixels inside).
inline std::vector<float> blur3(const std::vector<float>& v, int w, int h) {
  std::vector<float> out(v.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0;
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          s += v[size_t(yy) * w + xx], ++n;
        }
      out[size_t(y) * w + x] = float(s / n);
    }
  return out;
}

inline double mean_all(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

// The names in a frame's CryptoStroke manifest ("<layer>/<id>"); empty if it has none.
inline std::set<std::string> stroke_names(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
  std::set<std::string> names;
  const OIIO::ImageSpec& spec = in->spec();
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    const std::string key = p.name().string();
    if (key.rfind("cryptomatte/", 0) != 0 || key.size() < 5 ||
        key.substr(key.size() - 5) != "/name" || p.get_string() != "CryptoStroke")
      continue;
    const std::string manifest =
        spec.get_string_attribute(key.substr(0, key.size() - 5) + "/manifest");
    const nlohmann::json j = nlohmann::json::parse(manifest);  // kept: items() refers to it
    for (const auto& [name, hex] : j.items()) names.insert(name);
  }
  return names;
}

struct ScaleComparison {
  std::map<std::string, double> layer_mean_ratio;  // small frame's mean ink / large frame's
  double ink_mean = 0;                             // ink.Y of the large frame, averaged down
  double blurred_ink_mad = 0;  // mean |small - large| after the blur, over ink_mean
  double ids_small_in_large = 0, ids_large_in_small = 0;  // shares of stroke names; NaN if none
};

// `small` is the frame at half the size of `large` (the same scene, frame and camera).
inline ScaleComparison compare_scales(const Frame& small, const Frame& large,
                                      const std::set<std::string>& small_ids = {},
                                      const std::set<std::string>& large_ids = {}) {
  if (large.width / 2 != small.width || large.height / 2 != small.height)
    throw std::runtime_error("the large frame is not twice the small one's size");
  ScaleComparison c;
  const int w = small.width, h = small.height;
  for (const auto& [name, ink] : small.layers) {
    auto it = large.layers.find(name);
    if (it == large.layers.end()) continue;
    const double big = mean_all(halve(it->second, large.width, large.height));
    c.layer_mean_ratio[name] = big > 0 ? mean_all(ink) / big : NAN;
  }
  const std::vector<float> down = halve(large.ink, large.width, large.height);
  c.ink_mean = mean_all(down);
  const std::vector<float> a = blur3(small.ink, w, h), b = blur3(down, w, h);
  double mad = 0;
  for (size_t i = 0; i < a.size(); ++i) mad += std::abs(double(a[i]) - b[i]);
  c.blurred_ink_mad = c.ink_mean > 0 ? mad / double(a.size()) / c.ink_mean : NAN;
  auto share_in = [](const std::set<std::string>& of, const std::set<std::string>& in) {
    if (of.empty()) return double(NAN);
    size_t n = 0;
    for (const std::string& s : of) n += in.count(s);
    return double(n) / double(of.size());
  };
  c.ids_small_in_large = share_in(small_ids, large_ids);
  c.ids_large_in_small = share_in(large_ids, small_ids);
  return c;
}

}  // namespace tsun::look
