// Small facts about file paths that several modules ask.
#pragma once
#include <string>

namespace tsun {

// The extension with its dot, in lower case: "DEM.TIF" -> ".tif"; "" when there is none.
std::string lower_extension(const std::string& path);

}  // namespace tsun
