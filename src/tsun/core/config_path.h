// Where tsun's shipped configuration lives (OCIO config, brush and paper presets): installed,
// <prefix>/share/tsun/config next to <prefix>/bin/tsun; in a build tree, the source's config/.
#pragma once
#include <string>

namespace tsun {

// The path of `relative` (e.g. "brushes/wolf.yaml") in the first config folder that has it,
// or an empty string.
std::string find_config_file(const std::string& relative);

// The first config folder that has the sub-folder `relative`, or an empty string.
std::string find_config_folder(const std::string& relative);

}  // namespace tsun
