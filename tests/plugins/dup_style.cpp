// A plugin that registers a style tsun already has (outline): it is skipped with a warning, and
// the built-in outline stays.
#include "tsun/style/plugin.h"

namespace {
std::vector<tsun::StyleInfo> twice() {
  tsun::StyleInfo info;
  info.name = "outline";
  info.layer = "outline_again";
  info.summary = "a second outline";
  info.create = [](const tsun::ParamSet&) { return std::unique_ptr<tsun::Style>(); };
  return {info};
}
}  // namespace

TSUN_PLUGIN(twice)
