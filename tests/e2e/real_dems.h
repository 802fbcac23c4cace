// The shared real DEMs of the look tests (issues 14 and 15): a bare DEM under samples/, the
// default (painter's) camera, the given styles at their defaults.
#pragma once
#include <fmt/format.h>

#include <ostream>
#include <string>
#include <vector>

namespace tsun::e2e {

struct Dem {
  const char* name;
  const char* file;  // under samples/
  double cell_size, height_scale;
  int width, height;
};

inline void PrintTo(const Dem& dem, std::ostream* os) {
  *os << dem.name;
}

// The three DEMs at 960x540.
inline constexpr Dem kKarakoram{
    "karakoram", "karakoram/karakoram_648x648_u16_feet.png", 90, 0.3048, 960, 540};
inline constexpr Dem kLiRiver{
    "li_river", "li_river/yangshuo_li_river_648x648_u16_feet.png", 90, 0.3048, 960, 540};
inline constexpr Dem kStHelens{
    "st_helens", "st_helens/st_helens_crater_2006_303x442_f32_utm10n.tif", 10, 1, 960, 540};

// The same at another size.
inline Dem at_size(Dem dem, const char* name, int width, int height) {
  dem.name = name, dem.width = width, dem.height = height;
  return dem;
}

// The scene text: the DEM, each style at its defaults, the frame's size.
inline std::string dem_scene(const Dem& dem, const std::vector<std::string>& styles) {
  std::string scene =
      fmt::format("terrain: {{source: {}/samples/{}, cell_size: {}, height_scale: {}}}\nstyles:\n",
                  TSUN_SOURCE_DIR, dem.file, dem.cell_size, dem.height_scale);
  for (const std::string& s : styles) scene += fmt::format("  - {{style: {}}}\n", s);
  scene += fmt::format("render: {{width: {}, height: {}}}\n", dem.width, dem.height);
  return scene;
}

}  // namespace tsun::e2e
