#include "tsun/brush/round_brush.h"

#include <algorithm>
#include <cmath>

#include "tsun/brush/cardinal_spline.h"

namespace tsun {

Mark RoundBrush::paint(const Stroke& stroke, int W, int H) const {
  Mark mark;
  mark.stroke_id = stroke.id;
  mark.layer = stroke.layer;
  if (stroke.points.empty()) return mark;
  std::vector<V2f> positions;
  float max_radius = 0;
  for (const StrokePoint& p : stroke.points) {
    positions.push_back(p.position);
    max_radius = std::max(max_radius, p.width * 0.5f);
  }
  // Dabs closer than a quarter of the smallest useful radius leave no gaps at any width.
  auto samples = sample_cardinal(positions, stroke.tension, 0.35f);
  float xmin = 1e30f, ymin = 1e30f, xmax = -1e30f, ymax = -1e30f;
  for (const auto& s : samples) {
    xmin = std::min(xmin, s.position.x), xmax = std::max(xmax, s.position.x);
    ymin = std::min(ymin, s.position.y), ymax = std::max(ymax, s.position.y);
  }
  int x0 = std::max(0, int(std::floor(xmin - max_radius - 1)));
  int y0 = std::max(0, int(std::floor(ymin - max_radius - 1)));
  int x1 = std::min(W, int(std::ceil(xmax + max_radius + 2)));
  int y1 = std::min(H, int(std::ceil(ymax + max_radius + 2)));
  if (x0 >= x1 || y0 >= y1) return mark;
  mark.x0 = x0, mark.y0 = y0, mark.width = x1 - x0, mark.height = y1 - y0;
  mark.ink.assign(size_t(mark.width) * mark.height, 0.0f);
  for (const auto& s : samples) {
    // Width and ink between control points follow the spline parameter linearly.
    size_t i = std::min(size_t(s.segment_position), stroke.points.size() - 1);
    float u = s.segment_position - float(i);
    const StrokePoint& a = stroke.points[i];
    const StrokePoint& b = stroke.points[std::min(i + 1, stroke.points.size() - 1)];
    float radius = 0.5f * (a.width + (b.width - a.width) * u);
    float ink = a.ink + (b.ink - a.ink) * u;
    if (radius <= 0 || ink <= 0) continue;
    // A disc narrower than a pixel lays proportionally less ink rather than vanishing.
    float coverage = std::min(1.0f, radius * 2);
    float r = std::max(radius, 0.5f);
    int bx0 = std::max(x0, int(std::floor(s.position.x - r - 1)));
    int bx1 = std::min(x1, int(std::ceil(s.position.x + r + 1)));
    int by0 = std::max(y0, int(std::floor(s.position.y - r - 1)));
    int by1 = std::min(y1, int(std::ceil(s.position.y + r + 1)));
    for (int y = by0; y < by1; ++y) {
      float* row = mark.ink.data() + size_t(y - y0) * mark.width - x0;
      float dy = y + 0.5f - s.position.y;
      for (int x = bx0; x < bx1; ++x) {
        float dx = x + 0.5f - s.position.x;
        float a = std::clamp(r + 0.5f - std::sqrt(dx * dx + dy * dy), 0.0f, 1.0f) * coverage * ink;
        // Within one stroke, dabs overlap without piling up: the brush is one wet shape.
        row[x] = std::max(row[x], a);
      }
    }
  }
  return mark;
}

}  // namespace tsun
