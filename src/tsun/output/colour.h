// Colour through OpenColorIO: the artist's colours into the working space (scene_linear),
// and the working space to a display for previews. Data layers are never colour-managed.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

class ColourManager {
 public:
  // Loads an OCIO config file; throws InputError naming it when OCIO refuses it.
  explicit ColourManager(const std::string& config_path);
  ~ColourManager();
  ColourManager(ColourManager&&) noexcept;

  const std::string& config_path() const { return config_path_; }
  const std::string& working_space() const { return working_space_; }  // scene_linear's space
  const std::string& display() const { return display_; }
  const std::string& view() const { return view_; }

  // From the color_picking role (sRGB-encoded in tsun's config) to the working space.
  V3f picked_to_working(const std::array<double, 3>& rgb) const;

  // Working-space RGB (interleaved, in place) to the default display and view: what a
  // preview shows. The processor is made once, with the config.
  void working_to_display(std::vector<float>& rgb) const;

  // Whether the config has a colour space (or role) of this name.
  bool has_space(const std::string& name) const;
  // The CIE Y (luminance, D65) of RGB pixels (interleaved, three floats each) in colour space
  // `from`; needs the config's cie_xyz_d65_interchange role.
  std::vector<float> luminance_of(std::vector<float> rgb, const std::string& from) const;

  // CIE xy of the working space's red, green, blue and white, for the EXR `chromaticities`.
  std::array<float, 8> chromaticities() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string config_path_, working_space_, display_, view_;
};

// The config tsun uses: --ocio if given, else $OCIO, else the one shipped in config/ocio.
std::string find_ocio_config(const std::string& from_command_line);

}  // namespace tsun
