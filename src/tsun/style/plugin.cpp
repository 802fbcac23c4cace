#include "tsun/style/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "tsun/core/error.h"

namespace tsun {
namespace fs = std::filesystem;

std::vector<std::string> plugin_folders(const std::vector<std::string>& extra) {
  std::vector<std::string> out;
  if (const char* path = std::getenv("TSUN_PLUGIN_PATH"); path && *path) {
    std::stringstream ss(path);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) out.push_back(dir);
  }
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

void load_style_plugins(const std::vector<std::string>& folders, StyleRegistry& registry) {
  for (const std::string& folder : folders) {
    if (!fs::is_directory(folder)) throw InputError({folder, 0, 0}, "plugin folder does not exist");
    std::vector<std::string> libraries;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".so") libraries.push_back(e.path().string());
    std::sort(libraries.begin(), libraries.end());
    for (const std::string& file : libraries) {
      void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) throw InputError({file, 0, 0}, fmt::format("cannot load plugin: {}", dlerror()));
      using Entry = const PluginInfo* (*)();
      auto entry = reinterpret_cast<Entry>(dlsym(handle, "tsun_plugin"));
      if (!entry) {
        dlclose(handle);
        throw InputError({file, 0, 0}, "not a tsun plugin: it has no tsun_plugin entry point");
      }
      const PluginInfo* info = entry();
      if (!info || info->abi_version != TSUN_PLUGIN_ABI) {
        const int version = info ? info->abi_version : -1;
        dlclose(handle);
        throw InputError({file, 0, 0}, fmt::format("plugin built for tsun plugin ABI {}, this tsun "
                                                   "loads ABI {}; rebuild it",
                                                   version, TSUN_PLUGIN_ABI));
      }
      for (StyleInfo& style : info->styles()) registry.add(std::move(style));
      // The handle stays open: the styles' code lives in the library.
    }
  }
}

}  // namespace tsun
