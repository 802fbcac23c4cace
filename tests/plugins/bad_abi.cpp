// A plugin built for another ABI: tsun must refuse it.
#include "tsun/style/plugin.h"

namespace {
std::vector<tsun::StyleInfo> no_styles() {
  return {};
}
}  // namespace

extern "C" const tsun::PluginInfo* tsun_plugin() {
  static const tsun::PluginInfo info{TSUN_PLUGIN_ABI + 998, no_styles};
  return &info;
}
