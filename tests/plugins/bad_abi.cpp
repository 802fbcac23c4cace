// A plugin built for another ABI: tsun must refuse it, from its fingerprint, before loading it.
// If it were loaded, its constructor would kill the process (the test sees a crash).
#include <cstdlib>

#include "tsun/style/plugin.h"

namespace {
std::vector<tsun::StyleInfo> no_styles() {
  return {};
}
__attribute__((constructor)) void loaded_too_early() {
  std::abort();
}
}  // namespace

extern "C" __attribute__((used)) const tsun::PluginFingerprint tsun_plugin_fingerprint = {
    "tsun-plugin-abi", TSUN_PLUGIN_ABI + 998, {0, 0, 0, 0, 0, 0}, __VERSION__};

extern "C" const tsun::PluginInfo* tsun_plugin() {
  static const tsun::PluginInfo info{TSUN_PLUGIN_ABI + 998, no_styles};
  return &info;
}
