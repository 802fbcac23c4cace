// The image module's side of core/image_io.h: its functions, and the ones that only it needs.
// Built into tsun_image.so, which the command loads (and into the tests, which link it in).
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <cstring>
#include <filesystem>

#include "cmd/info.h"
#include "tsun/core/error.h"
#include "tsun/core/image_file.h"
#include "tsun/core/image_io.h"
#include "tsun/picture/mesh_guide.h"
#include "tsun/terrain/readers.h"
#include "tsun/version.h"

namespace tsun {
namespace {
namespace fs = std::filesystem;

std::shared_ptr<const Grid<float>> read_mask(const std::string& file) {
  auto in = open_image_file(file, "the mask");
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384)
    throw InputError({file, 0, 0}, fmt::format("the mask is {} x {}; tsun reads masks up to "
                                               "16384 x 16384",
                                               spec.width, spec.height));
  // Only the first channel is used: only it is read, whatever the channel count.
  std::vector<float> pixels(size_t(spec.width) * spec.height);
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError({file, 0, 0}, fmt::format("cannot read the mask: {}", in->geterror()));
  auto mask = std::make_shared<Grid<float>>(spec.width, spec.height, 0.0f);
  for (size_t i = 0; i < mask->size(); ++i) mask->data()[i] = pixels[i];
  return mask;
}

// A frame written by tsun is complete or absent (atomic rename); still, make sure it opens.
bool complete_exr(const std::string& path) {
  if (!fs::exists(path)) return false;
  auto in = OIIO::ImageInput::create("openexr");
  OIIO::ImageSpec spec;
  const bool ok = in && in->open(path, spec) && spec.width > 0;
  OIIO::geterror();  // a broken frame is re-rendered; its message is not printed at exit
  return ok;
}

bool complete_preview(const std::string& path) {
  if (!fs::exists(path)) return false;
  try {
    return open_image_file(path, "the preview")->spec().width > 0;
  } catch (const InputError&) {
    return false;
  }
}

void configure(int threads) {
  // OpenImageIO's and OpenEXR's own pools (EXR compression) keep to tsun's count: a farm slot
  // of one core gets one, a Slurm task on two cores of a large node two.
  OIIO::attribute("threads", threads);
  OIIO::attribute("exr_threads", threads);
  // Refuse absurd images before a decoder allocates them (OpenEXR 3.1 has heap CVEs).
  OIIO::attribute("limits:imagesize_MB", 8192);
}

constexpr ImageIo kImageIo{&read_height_map,    &read_mask,    &load_picture,
                           &write_mesh_guide,   &write_exr,    &encode_preview,
                           &write_preview_file, &complete_exr, &complete_preview,
                           &run_info,           &configure};

}  // namespace
}  // namespace tsun

extern "C" const tsun::ImageIo* tsun_image_io(const char* version, unsigned long size) {
  if (std::strcmp(version, TSUN_VERSION) != 0 || size != sizeof(tsun::ImageIo)) return nullptr;
  return &tsun::kImageIo;
}
