#include "tsun/picture/picture.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsun/core/error.h"
#include "tsun/core/image_file.h"

namespace tsun {

Picture load_picture(const std::string& path, const std::string& colour_space,
                     const ColourManager& colour) {
  auto in = open_image_file(path, "the picture");
  const OIIO::ImageSpec spec = in->spec();
  // Grey or colour: at most the first three channels are read (a crafted file may declare
  // thousands).
  const int W = spec.width, H = spec.height, C = std::min(spec.nchannels, 3);
  if (W < 8 || H < 8 || W > 16384 || H > 16384)
    throw InputError({path, 0, 0}, fmt::format("the picture is {} x {}; tsun paints pictures from "
                                               "8 x 8 to 16384 x 16384",
                                               W, H));
  std::vector<float> pixels(size_t(W) * H * C);
  if (!in->read_image(0, 0, 0, C, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError({path, 0, 0}, fmt::format("cannot read the picture: {}", in->geterror()));
  Picture pic;
  pic.file = path;
  pic.colour_space = colour_space;
  if (pic.colour_space.empty()) {
    const std::string tagged = spec.get_string_attribute("oiio:ColorSpace");
    pic.colour_space = tagged == "sRGB" || spec.format.basetype == OIIO::TypeDesc::UINT8
                           ? "color_picking"
                           : "scene_linear";
  }
  // Grey pictures repeat their one channel; alpha and any others are ignored.
  std::vector<float> rgb(size_t(W) * H * 3);
  for (size_t p = 0; p < size_t(W) * H; ++p)
    for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = pixels[p * C + std::min(c, C < 3 ? 0 : c)];
  const std::vector<float> y = colour.luminance_of(std::move(rgb), pic.colour_space);
  pic.lightness = Grid<float>(W, H, 0.0f);
  for (size_t p = 0; p < y.size(); ++p) {
    // CIE L*, scaled to [0, 1].
    const double Y = std::clamp(double(y[p]), 0.0, 1.0);
    const double f = Y > 216.0 / 24389 ? std::cbrt(Y) : (24389.0 / 27 * Y + 16) / 116;
    pic.lightness.data()[p] = float(std::clamp((116 * f - 16) / 100, 0.0, 1.0));
  }
  return pic;
}

}  // namespace tsun
