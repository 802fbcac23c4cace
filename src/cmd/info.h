#pragma once
#include <string>

namespace tsun {
// `tsun info FILE`: what a scene, a terrain or an output EXR holds, on stdout.
int run_info(const std::string& path);
}  // namespace tsun
