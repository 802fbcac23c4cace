// Picture mode (thesis chapter 6) by its rules: the painting mesh's corners on the contour and
// no folds, knots denser where the picture is dark, stroke lengths, crossing angles, no ink
// outside the contours.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <numbers>
#include <set>

#include "test_files.h"
#include "tsun/brush/cardinal_spline.h"
#include "tsun/output/colour.h"
#include "tsun/picture/picture_strokes.h"
#include "tsun/render/ink.h"

namespace tsun {
namespace {

namespace fs = std::filesystem;
using testing::temp_folder;
using testing::write_text;

// A grey picture: dark (sRGB 0.15) on the left half, light (0.85) on the right.
std::string halves_picture(const fs::path& dir, int w = 400, int h = 300) {
  const std::string path = (dir / "halves.png").string();
  std::vector<float> px(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) px[size_t(y) * w + x] = x < w / 2 ? 0.15f : 0.85f;
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::UINT8);
  EXPECT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) &&
              out->close());
  return path;
}

// A painting file on the halves picture: one rounded-rectangle region across both halves.
std::string painting(const fs::path& dir, const std::string& region_extra,
                     const std::string& style = "hemp_fiber") {
  halves_picture(dir);
  return write_text(
      dir / "p.yaml",
      "picture: halves.png\n"
      "diffusion: {enabled: false}\n"
      "seed: 3\n"
      "regions:\n"
      "  - style: " +
          style +
          "\n"
          "    contour: [[40, 40], [200, 30], [360, 40], [370, 150], [360, 260],\n"
          "              [200, 270], [40, 260], [30, 150], [40, 40]]\n"
          "    corners: {lu: [45, 45], ru: [355, 45], rd: [355, 255], ld: [45, 255]}\n" +
          region_extra);
}

struct Loaded {
  ColourManager colour{find_ocio_config("")};
  PaintingFile file;
  PictureStrokes strokes;
  explicit Loaded(const std::string& path)
      : file(load_painting_file(path, colour)), strokes(picture_strokes(file)) {}
};

double polygon_distance(const std::vector<V2d>& poly, const V2d& p) {
  double best = INFINITY;
  for (size_t i = 0; i < poly.size(); ++i) {
    const V2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const V2d d = b - a;
    const double t = std::clamp((p - a).dot(d) / std::max(1e-12, d.dot(d)), 0.0, 1.0);
    best = std::min(best, (a + d * t - p).length());
  }
  return best;
}

TEST(PictureMesh, CornersLieOnTheContourAndNoCellFolds) {
  auto dir = temp_folder();
  Loaded l(painting(dir, ""));
  // And the sample's three regions.
  Loaded sample(std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai.yaml");
  for (const PaintingFile* f : {&l.file, &sample.file})
    for (const PaintingRegion& r : f->regions) {
      const Corners c = r.mesh.corners();
      for (const V2d& p : {c.lu, c.ld, c.ru, c.rd})
        EXPECT_LT(polygon_distance(r.contour.polygon(), p), 0.5) << p;
      EXPECT_FALSE(r.mesh.folded_cell().has_value());
      // Every vertex on the mesh's border lies on the contour too.
      for (int k = 0; k <= PaintingMesh::kCells; ++k)
        for (const V2d& p : {r.mesh.vertex(k, 0), r.mesh.vertex(k, PaintingMesh::kCells),
                             r.mesh.vertex(0, k), r.mesh.vertex(PaintingMesh::kCells, k)})
          EXPECT_LT(polygon_distance(r.contour.polygon(), p), 0.5) << p;
      // The mesh and its inverse agree.
      for (double u : {0.05, 0.33, 0.5, 0.91})
        for (double v : {0.07, 0.5, 0.75}) {
          const std::optional<V2d> uv = r.mesh.uv_of(r.mesh.at(u, v));
          ASSERT_TRUE(uv.has_value());
          EXPECT_NEAR(uv->x, u, 1e-6);
          EXPECT_NEAR(uv->y, v, 1e-6);
        }
    }
}

TEST(PictureKnots, TheDarkerHalfGetsMoreKnotsPerArea) {
  auto dir = temp_folder();
  Loaded l(painting(dir, ""));
  const auto& knots = l.strokes.regions[0].knots;
  ASSERT_GT(knots.size(), 50u);
  size_t dark = 0, light = 0;
  for (const Knot& k : knots) (k.position.x < 200 ? dark : light) += 1;
  // The contour is symmetric about x = 200, so the halves have the same area.
  EXPECT_GT(double(dark), 2.0 * double(light)) << dark << " vs " << light;
  // No two knots closer than the smaller exclusive radius.
  const double r = l.file.regions[0].params.exclusive_radius;
  for (size_t i = 0; i < knots.size(); ++i)
    for (size_t j = i + 1; j < knots.size(); ++j)
      EXPECT_GE((knots[i].position - knots[j].position).length(), r);
}

// The rows of the mesh a stroke's painted path crosses, from samples of its spline.
int rows_crossed(const PaintingMesh& mesh, const Stroke& s) {
  std::vector<V2f> pts;
  for (const StrokePoint& p : s.points) pts.push_back(p.position);
  double lo = INFINITY, hi = -INFINITY;
  for (const SplineSample& q : sample_cardinal(pts, s.tension, 1.0f))
    if (auto uv = mesh.uv_of(V2d(q.position.x, q.position.y)))
      lo = std::min(lo, uv->y), hi = std::max(hi, uv->y);
  return int(std::lround((hi - lo) * PaintingMesh::kCells));
}

TEST(PictureStrokes, LengthsAverageTheRequestedRows) {
  for (int length : {2, 5, 8}) {
    auto dir = temp_folder();
    Loaded l(painting(dir, "    length: " + std::to_string(length) + "\n    perturb: 0\n"));
    const auto& texture = l.strokes.regions[0].texture;
    ASSERT_GT(texture.size(), 30u);
    double sum = 0;
    for (const TextureStroke& t : texture) sum += rows_crossed(l.file.regions[0].mesh, t.stroke);
    EXPECT_NEAR(sum / double(texture.size()), length, 1.0) << "length " << length;
  }
}

// The direction of a stroke's line at its knot, in degrees in [0, 180).
double direction_at_knot(const Stroke& s, const V2d& knot) {
  size_t k = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
    if ((V2d(s.points[i].position.x, s.points[i].position.y) - knot).length() <
        (V2d(s.points[k].position.x, s.points[k].position.y) - knot).length())
      k = i;
  const V2f a = s.points[k > 0 ? k - 1 : k].position;
  const V2f b = s.points[k + 1 < s.points.size() ? k + 1 : k].position;
  double deg = std::atan2(double(b.y - a.y), double(b.x - a.x)) * 180 / std::numbers::pi;
  return std::fmod(deg + 360, 180);
}

TEST(PictureStrokes, CrossingAnglesCentreOnBeta) {
  for (int beta : {30, 60}) {
    auto dir = temp_folder();
    Loaded l(painting(dir, "    crossing: 1\n    beta: " + std::to_string(beta) + "\n"));
    const RegionStrokes& r = l.strokes.regions[0];
    double sum = 0;
    int pairs = 0;
    for (size_t i = 0; i + 1 < r.texture.size(); ++i) {
      const TextureStroke &p = r.texture[i], &s = r.texture[i + 1];
      if (p.secondary || !s.secondary || p.knot != s.knot) continue;
      const V2d at = r.knots[p.knot].position;
      double d = std::abs(direction_at_knot(p.stroke, at) - direction_at_knot(s.stroke, at));
      if (d > 90) d = 180 - d;  // lines: the angle between them, at most 90
      sum += d, ++pairs;
    }
    ASSERT_GT(pairs, 30);
    EXPECT_NEAR(sum / pairs, beta, 5.0) << "beta " << beta << " over " << pairs << " pairs";
  }
}

TEST(PictureStrokes, NoInkOutsideTheContourBeyondTheBrushAndTheDiffusion) {
  auto dir = temp_folder();
  for (const char* style : {"hemp_fiber", "axe_cut"})
    for (bool diffusion : {false, true}) {
      const std::string extra = std::string("    perturb: 4\n") +
                                (diffusion ? "diffusion: {enabled: true, max_steps: 40}\n" : "");
      std::string file = painting(dir, extra, style);
      if (diffusion) {  // the painting file's own diffusion line gives way to the test's
        std::string text = testing::read_bytes(file);
        text.erase(text.find("diffusion: {enabled: false}\n"), 28);
        file = write_text(dir / "p.yaml", text);
      }
      Loaded l(file);
      const Grid<float>& pic = l.file.picture.lightness;
      const int W = pic.width(), H = pic.height();
      InkResult ink = lay_ink(l.strokes.strokes, l.file.seed, l.strokes.layers, W, H, l.file.paper,
                              make_sheet(l.file.paper, W, H));
      const PaintingRegion& r = l.file.regions[0];
      const int layer = 1;  // after the outline
      ASSERT_EQ(l.strokes.layers[layer], style);
      // The brush reaches its semi-axis B past a control point; the ink then runs a few
      // papels further in 40 steps of diffusion.
      const double reach = r.params.size + 1.5 + (diffusion ? 12 : 0);
      double inside = 0, beyond = 0;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const float v = ink.canvas.layer(layer).at(x, y);
          const V2d p(x + 0.5, y + 0.5);
          if (r.contour.contains(p))
            inside += v;
          else if (polygon_distance(r.contour.polygon(), p) > reach)
            beyond += v;
        }
      EXPECT_GT(inside, 100) << style;
      EXPECT_EQ(ink.diffusion.steps > 0, diffusion);
      EXPECT_LE(beyond, 1e-4 * inside) << style << (diffusion ? " with diffusion" : "");
    }
}

}  // namespace
}  // namespace tsun
