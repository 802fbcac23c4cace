#include "tsun/output/painting.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <exception>

#include "tsun/core/hash.h"
#include "tsun/core/image_io.h"
#include "tsun/output/colour.h"

namespace tsun {

Painting compose(Canvas canvas, V3f paper, V3f ink_rgb) {
  const int W = canvas.width(), H = canvas.height();
  Painting p{std::move(canvas), {}, Grid<float>(W, H), Grid<float>(W, H), Grid<float>(W, H)};
  p.ink = p.canvas.total_ink();
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      // The recombination rule of the design, which compositors rely on.
      float k = std::min(p.ink.at(x, y), 1.0f);
      V3f c = paper * (1 - k) + ink_rgb * k;
      p.r.at(x, y) = c.x, p.g.at(x, y) = c.y, p.b.at(x, y) = c.z;
    }
  });
  return p;
}

ExrHeader sheet_header(const ColourManager& colour, V3f paper_rgb, V3f ink_rgb,
                       const std::string& source, const std::string& source_text) {
  ExrHeader h;
  h.colour_space = colour.working_space();
  h.paper_rgb = paper_rgb, h.ink_rgb = ink_rgb;
  h.chromaticities = colour.chromaticities();
  h.has_camera = false;
  h.scene_hash = ContentHash().add(source_text).hex();
  h.scene_file = source;
  return h;
}

void write_painting(const Painting& p, const std::vector<ExrChannel>& extra,
                    const ExrHeader& header, const std::string& path,
                    const std::string& preview_path, const ColourManager& colour,
                    const std::vector<ExrChannelGroup>& groups) {
  std::vector<ExrChannel> channels{{"R", p.r.data()},
                                   {"G", p.g.data()},
                                   {"B", p.b.data()},
                                   {"A", nullptr, 1.0f},
                                   {"ink.Y", p.ink.data()}};
  const std::vector<std::string>& layers = p.canvas.layer_names();
  for (size_t i = 0; i < layers.size(); ++i)
    channels.push_back({layers[i] + ".Y", p.canvas.layer(int(i)).data()});
  channels.push_back({"water.Y", p.canvas.water().data()});
  for (const ExrChannel& c : extra) channels.push_back(c);
  ExrHeader h = header;
  h.ink_layers = layers;
  // The preview is made beside the EXR's write (its colour transform and encoder are one
  // thread's work, the EXR's zip leaves room), and lands only once the EXR has.
  std::vector<unsigned char> preview;
  std::exception_ptr preview_error;
  tbb::task_group making;
  if (!preview_path.empty())
    making.run([&] {
      try {
        preview = image_io().encode_preview(preview_path, p.width(), p.height(), p.r.data(),
                                            p.g.data(), p.b.data(), colour);
      } catch (...) {
        preview_error = std::current_exception();
      }
    });
  try {
    image_io().write_exr(path, p.width(), p.height(), channels, h, groups);
  } catch (...) {
    making.wait();
    throw;
  }
  making.wait();
  if (preview_error) std::rethrow_exception(preview_error);
  if (!preview_path.empty()) image_io().write_preview_file(preview_path, preview);
}

}  // namespace tsun
