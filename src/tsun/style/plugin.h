// Styles from shared libraries. A plugin exports `tsun_plugin`, returning its ABI version and
// its styles; tsun refuses a library without the entry point or built for another ABI. Found
// in the folders of $TSUN_PLUGIN_PATH (colon-separated) and --plugin-path.
#pragma once
#include <string>
#include <vector>

#include "tsun/style/registry.h"

// Bump whenever StyleInfo, Style, FrameView, Stroke or anything they hold changes layout.
#define TSUN_PLUGIN_ABI 1

namespace tsun {

struct PluginInfo {
  int abi_version;
  std::vector<StyleInfo> (*styles)();
};

// Every *.so in the folders; a bad library throws InputError naming it. Libraries stay loaded
// for the life of the process (their styles' code lives in them).
void load_style_plugins(const std::vector<std::string>& folders, StyleRegistry& registry);

// The folders of $TSUN_PLUGIN_PATH, then `extra`.
std::vector<std::string> plugin_folders(const std::vector<std::string>& extra);

}  // namespace tsun

// What a plugin defines, once: TSUN_PLUGIN(my_styles_function)
#define TSUN_PLUGIN(styles_function)                                      \
  extern "C" const tsun::PluginInfo* tsun_plugin() {                      \
    static const tsun::PluginInfo info{TSUN_PLUGIN_ABI, styles_function}; \
    return &info;                                                         \
  }
