#include "tsun/output/colour.h"

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "tsun/core/config_path.h"
#include "tsun/core/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace tsun {
namespace fs = std::filesystem;

struct ColourManager::Impl {
  OCIO::ConstConfigRcPtr config;
  OCIO::ConstCPUProcessorRcPtr picked_to_working;
  OCIO::ConstCPUProcessorRcPtr working_to_xyz;  // null when the config has no XYZ role
  OCIO::ConstCPUProcessorRcPtr working_to_display;
};

ColourManager::ColourManager(const std::string& path) : impl_(new Impl), config_path_(path) {
  try {
    impl_->config = OCIO::Config::CreateFromFile(path.c_str());
    impl_->config->validate();
    auto working = impl_->config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
    if (!working) throw InputError({path, 0, 0}, "the OCIO config has no scene_linear role");
    working_space_ = working->getName();
    impl_->picked_to_working =
        impl_->config->getProcessor(OCIO::ROLE_COLOR_PICKING, OCIO::ROLE_SCENE_LINEAR)
            ->getDefaultCPUProcessor();
    if (impl_->config->getColorSpace("cie_xyz_d65_interchange"))
      impl_->working_to_xyz =
          impl_->config->getProcessor(OCIO::ROLE_SCENE_LINEAR, "cie_xyz_d65_interchange")
              ->getDefaultCPUProcessor();
    display_ = impl_->config->getDefaultDisplay();
    view_ = impl_->config->getDefaultView(display_.c_str());
    auto to_display = OCIO::DisplayViewTransform::Create();
    to_display->setSrc(working_space_.c_str());
    to_display->setDisplay(display_.c_str());
    to_display->setView(view_.c_str());
    impl_->working_to_display = impl_->config->getProcessor(to_display)->getDefaultCPUProcessor();
  } catch (const OCIO::Exception& e) {
    throw InputError({path, 0, 0}, fmt::format("OpenColorIO: {}", e.what()));
  }
}

ColourManager::~ColourManager() = default;
ColourManager::ColourManager(ColourManager&&) noexcept = default;

V3f ColourManager::picked_to_working(const std::array<double, 3>& rgb) const {
  float px[3] = {float(rgb[0]), float(rgb[1]), float(rgb[2])};
  impl_->picked_to_working->applyRGB(px);
  return V3f(px[0], px[1], px[2]);
}

void ColourManager::working_to_display(std::vector<float>& rgb) const {
  // A run of pixels at a time: OCIO works a row of its image at once through a buffer of that
  // row's width, so the whole frame as one row was a fresh 33 MB at 1080p (zeroed by the
  // kernel, then by OCIO) and every operator's pass over it went out to memory. Each pixel is
  // worked out alone, so the pixels are the same however they are cut.
  constexpr size_t kRun = 4096;
  const size_t pixels = rgb.size() / 3;
  for (size_t first = 0; first < pixels; first += kRun) {
    OCIO::PackedImageDesc image(rgb.data() + first * 3, long(std::min(kRun, pixels - first)), 1, 3);
    impl_->working_to_display->apply(image);
  }
}

bool ColourManager::has_space(const std::string& name) const {
  return bool(impl_->config->getColorSpace(name.c_str()));
}

std::vector<float> ColourManager::luminance_of(std::vector<float> rgb,
                                               const std::string& from) const {
  if (!impl_->config->getColorSpace("cie_xyz_d65_interchange"))
    throw Failure(
        fmt::format("the OCIO config {} has no cie_xyz_d65_interchange role", config_path_));
  std::vector<float> y(rgb.size() / 3);
  if (y.empty()) return y;
  try {
    auto to_xyz = impl_->config->getProcessor(from.c_str(), "cie_xyz_d65_interchange")
                      ->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), long(y.size()), 1, 3);
    to_xyz->apply(image);
  } catch (const OCIO::Exception& e) {
    throw Failure(fmt::format("OpenColorIO: {}", e.what()));
  }
  for (size_t i = 0; i < y.size(); ++i) y[i] = rgb[i * 3 + 1];
  return y;
}

std::array<float, 8> ColourManager::chromaticities() const {
  // The primaries of the well-known working spaces; others are measured through XYZ (which
  // gives them as adapted to D65, the config's interchange white).
  if (working_space_ == "ACEScg")
    return {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};
  if (working_space_ == "ACES2065-1")
    return {0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.077f, 0.32168f, 0.33767f};
  if (!impl_->working_to_xyz)
    return {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};  // Rec.709
  std::array<float, 8> out{};
  const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) {
    float px[3] = {colours[i][0], colours[i][1], colours[i][2]};
    impl_->working_to_xyz->applyRGB(px);
    float sum = px[0] + px[1] + px[2];
    out[i * 2] = sum != 0 ? px[0] / sum : 0;
    out[i * 2 + 1] = sum != 0 ? px[1] / sum : 0;
  }
  return out;
}

std::string find_ocio_config(const std::string& from_command_line) {
  if (!from_command_line.empty()) {
    if (!fs::exists(from_command_line))
      throw InputError({from_command_line, 0, 0}, "no such OCIO config");
    return from_command_line;
  }
  if (const char* env = std::getenv("OCIO"); env && *env) {
    if (!fs::exists(env)) throw InputError({env, 0, 0}, "$OCIO names a file that does not exist");
    return env;
  }
  if (std::string shipped = find_config_file("ocio/config.ocio"); !shipped.empty()) return shipped;
  throw Failure("cannot find tsun's OCIO config; set $OCIO or pass --ocio");
}

}  // namespace tsun
