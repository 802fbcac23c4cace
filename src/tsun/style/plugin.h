// Styles from shared libraries. A plugin exports `tsun_plugin`, returning its ABI version and
// its styles, and carries an ABI fingerprint (TSUN_PLUGIN defines both). Found in the folders of
// $TSUN_PLUGIN_PATH (colon-separated) and --plugin-path.
//
// Before a library is loaded (and its constructors run), tsun refuses it if it, or its folder,
// is writable by others, or if its fingerprint (ABI number, compiler, sizes of the structures
// shared with tsun) differs from tsun's own. A refused or broken plugin is skipped with a
// warning naming it; the other plugins and the built-in styles still load.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tsun/core/log.h"
#include "tsun/style/registry.h"

// Bump whenever StyleInfo, Style, FrameView, Stroke or anything they hold changes meaning; the
// fingerprint catches size changes and another compiler by itself.
#define TSUN_PLUGIN_ABI 3

namespace tsun {

struct PluginInfo {
  int abi_version;
  std::vector<StyleInfo> (*styles)();
};

// Found in the library's bytes, without loading it: magic, then what must match.
struct PluginFingerprint {
  char magic[16];
  uint32_t abi;
  uint32_t sizes[6];
  char compiler[128];
};

#define TSUN_PLUGIN_FINGERPRINT                                                \
  {                                                                            \
    "tsun-plugin-abi", TSUN_PLUGIN_ABI,                                        \
        {uint32_t(sizeof(tsun::StyleInfo)), uint32_t(sizeof(tsun::FrameView)), \
         uint32_t(sizeof(tsun::Stroke)),    uint32_t(sizeof(tsun::ParamDecl)), \
         uint32_t(sizeof(tsun::ParamSet)),  uint32_t(sizeof(std::string))},    \
        __VERSION__                                                            \
  }

// tsun's own fingerprint, as a plugin built with this tsun carries it.
const PluginFingerprint& plugin_fingerprint();

// Every *.so in the folders; a folder that does not exist throws InputError naming it; a bad
// library is skipped with a warning on `log`. Libraries stay loaded for the life of the process
// (their styles' code lives in them).
void load_style_plugins(const std::vector<std::string>& folders, StyleRegistry& registry,
                        const Log& log);

// The folders of $TSUN_PLUGIN_PATH, then `extra`.
std::vector<std::string> plugin_folders(const std::vector<std::string>& extra);

}  // namespace tsun

// What a plugin defines, once: TSUN_PLUGIN(my_styles_function)
#define TSUN_PLUGIN(styles_function)                                               \
  extern "C" __attribute__((used, visibility("default")))                          \
  const tsun::PluginFingerprint tsun_plugin_fingerprint = TSUN_PLUGIN_FINGERPRINT; \
  extern "C" const tsun::PluginInfo* tsun_plugin() {                               \
    static const tsun::PluginInfo info{TSUN_PLUGIN_ABI, styles_function};          \
    return &info;                                                                  \
  }
