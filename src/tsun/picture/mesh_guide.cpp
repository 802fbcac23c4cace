#include "tsun/picture/mesh_guide.h"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include <array>
#include <cmath>

#include "tsun/core/error.h"
#include "tsun/output/atomic_file.h"

namespace tsun {

void write_mesh_guide(const std::string& path, const PaintingFile& file,
                      const PictureStrokes& strokes) {
  const Grid<float>& l = file.picture.lightness;
  OIIO::ImageSpec spec(l.width(), l.height(), 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf guide(spec);
  for (int y = 0; y < l.height(); ++y)
    for (int x = 0; x < l.width(); ++x) {
      const float g = 0.25f + 0.7f * l.at(x, y);  // dimmed, so the lines show
      const float px[3] = {g, g, g};
      guide.setpixel(x, y, px);
    }
  auto line = [&](const V2d& a, const V2d& b, std::array<float, 3> c) {
    OIIO::ImageBufAlgo::render_line(guide, int(std::lround(a.x)), int(std::lround(a.y)),
                                    int(std::lround(b.x)), int(std::lround(b.y)),
                                    OIIO::cspan<float>(c));
  };
  auto mark = [&](const V2d& p, int r, std::array<float, 3> c, bool fill) {
    OIIO::ImageBufAlgo::render_box(guide, int(p.x) - r, int(p.y) - r, int(p.x) + r, int(p.y) + r,
                                   OIIO::cspan<float>(c), fill);
  };
  for (size_t i = 0; i < file.regions.size(); ++i) {
    const PaintingRegion& r = file.regions[i];
    constexpr int n = PaintingMesh::kCells;
    for (int k = 0; k <= n; ++k)
      for (int m = 0; m < n; ++m) {
        line(r.mesh.vertex(m, k), r.mesh.vertex(m + 1, k), std::array<float, 3>{0.1f, 0.7f, 0.2f});
        line(r.mesh.vertex(k, m), r.mesh.vertex(k, m + 1), std::array<float, 3>{0.1f, 0.7f, 0.2f});
      }
    const auto& poly = r.contour.polygon();
    for (size_t k = 0; k < poly.size(); ++k)
      line(poly[k], poly[(k + 1) % poly.size()], std::array<float, 3>{0.9f, 0.1f, 0.1f});
    const Corners c = r.mesh.corners();
    for (const V2d& p : {c.lu, c.ld, c.ru, c.rd})
      mark(p, 4, std::array<float, 3>{1.0f, 0.85f, 0.1f}, true);
    for (const Knot& k : strokes.regions[i].knots)
      mark(k.position, 1, std::array<float, 3>{0.0f, 0.0f, 0.0f}, true);
    for (const V2d& p : {r.given.lu, r.given.ld, r.given.ru, r.given.rd})
      mark(p, 5, std::array<float, 3>{0.1f, 0.3f, 1.0f}, false);
  }
  write_atomically(path, [&](const std::string& tmp) {
    OIIO::ImageSpec out_spec(l.width(), l.height(), 3, OIIO::TypeDesc::UINT8);
    out_spec.attribute("oiio:ColorSpace", "sRGB");
    const std::string ext = path.substr(path.find_last_of('.') + 1);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw Failure(fmt::format("{}: OpenImageIO cannot write .{} files", path, ext));
    std::vector<float> pixels(size_t(l.width()) * l.height() * 3);
    guide.get_pixels(guide.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
    if (!out->open(tmp, out_spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) ||
        !out->close())
      throw Failure(fmt::format("{}: cannot write the mesh guide: {}", path, out->geterror()));
  });
}

}  // namespace tsun
