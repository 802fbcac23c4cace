#include "tsun/picture/picture_strokes.h"

#include <algorithm>

namespace tsun {

PictureStrokes picture_strokes(const PaintingFile& f) {
  PictureStrokes out;
  auto layer_of = [&](const std::string& name) {
    auto it = std::find(out.layers.begin(), out.layers.end(), name);
    if (it != out.layers.end()) return int(it - out.layers.begin());
    out.layers.push_back(name);
    return int(out.layers.size() - 1);
  };
  if (f.outline.enabled) layer_of("outline");
  for (size_t i = 0; i < f.regions.size(); ++i) {
    const PaintingRegion& r = f.regions[i];
    const int layer = layer_of(r.style == PictureStyle::HempFiber ? "hemp_fiber" : "axe_cut");
    // Ids: region i's strokes from (i + 1) * 2^32; its outline at the top of that range.
    const uint64_t base = uint64_t(i + 1) << 32;
    RegionStrokes rs;
    rs.knots = place_knots(r.contour, r.mesh, f.picture.lightness, r.params, f.seed + base);
    rs.texture = knot_strokes(r.contour, r.mesh, rs.knots, f.picture.lightness, r.params, r.style,
                              r.brush, layer, f.seed, base);
    for (const TextureStroke& t : rs.texture) out.strokes.push_back(t.stroke);
    out.regions.push_back(std::move(rs));
  }
  if (f.outline.enabled)
    for (size_t i = 0; i < f.regions.size(); ++i) {
      const Contour& c = f.regions[i].contour;
      Stroke s;
      s.id = (uint64_t(i + 1) << 32) + 0xffffffffull;
      s.layer = 0;
      s.technique = Technique::Vertical;
      s.tension = float(c.tension());
      s.brush = f.outline.brush;
      const float b = float(f.outline.size), a = 0.6f * b;
      std::vector<V2d> ring = c.control();
      ring.push_back(ring.front());  // round to the start again
      for (const V2d& p : ring)
        s.points.push_back(
            {V2f(float(p.x), float(p.y)), a, b, float(f.outline.pressure), float(f.outline.ink)});
      out.strokes.push_back(std::move(s));
    }
  return out;
}

}  // namespace tsun
