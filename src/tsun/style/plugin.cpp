#include "tsun/style/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsun/core/error.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

// Why `path` (after links) may not be trusted: writable by group-less others, or not ours or
// root's. Empty when it is fine.
std::string unsafe_because(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "cannot be examined";
  if (st.st_mode & S_IWOTH) return "is writable by every user";
  if (st.st_uid != 0 && st.st_uid != ::geteuid()) return "belongs to another user";
  return {};
}

// The fingerprint a library carries, read from its bytes (not loaded): "" when it matches tsun's.
std::string fingerprint_mismatch(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const PluginFingerprint& ours = plugin_fingerprint();
  const size_t at = bytes.find(std::string(ours.magic, sizeof ours.magic));
  if (at == std::string::npos || bytes.size() - at < sizeof(PluginFingerprint))
    return fmt::format(
        "it has no tsun plugin ABI fingerprint (not built with TSUN_PLUGIN of "
        "tsun ABI {}); rebuild it",
        TSUN_PLUGIN_ABI);
  PluginFingerprint theirs{};
  std::memcpy(&theirs, bytes.data() + at, sizeof theirs);
  theirs.compiler[sizeof theirs.compiler - 1] = '\0';
  if (theirs.abi != ours.abi)
    return fmt::format("built for tsun plugin ABI {}, this tsun loads ABI {}; rebuild it",
                       theirs.abi, ours.abi);
  if (std::memcmp(theirs.sizes, ours.sizes, sizeof ours.sizes) != 0)
    return fmt::format(
        "its ABI fingerprint differs (structure sizes); rebuild it against this "
        "tsun (ABI {})",
        ours.abi);
  if (std::strcmp(theirs.compiler, ours.compiler) != 0)
    return fmt::format("built by compiler '{}', this tsun by '{}' (ABI fingerprint); rebuild it",
                       theirs.compiler, ours.compiler);
  return {};
}

// Loads one library into `registry`, or says why not.
std::string load_one(const std::string& file, StyleRegistry& registry) {
  std::error_code ec;
  const fs::path real = fs::canonical(file, ec);
  if (ec) return "cannot resolve its path";
  for (const fs::path& p : {real, real.parent_path()})
    if (std::string why = unsafe_because(p); !why.empty())
      return fmt::format("{} {}", p.string(), why);
  if (std::string why = fingerprint_mismatch(real.string()); !why.empty()) return why;
  void* handle = dlopen(real.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return fmt::format("cannot load it: {}", dlerror());
  using Entry = const PluginInfo* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "tsun_plugin"));
  if (!entry) {
    dlclose(handle);
    return "not a tsun plugin: it has no tsun_plugin entry point";
  }
  const PluginInfo* info = entry();
  if (!info || info->abi_version != TSUN_PLUGIN_ABI || !info->styles) {
    dlclose(handle);
    return fmt::format("built for tsun plugin ABI {}, this tsun loads ABI {}; rebuild it",
                       info ? info->abi_version : -1, TSUN_PLUGIN_ABI);
  }
  // All of its styles or none: a style registered twice leaves the registry as it was.
  StyleRegistry trial = registry;
  try {
    for (StyleInfo& style : info->styles()) trial.add(std::move(style));
  } catch (const std::exception& e) {
    return e.what();  // the handle stays open: a StyleInfo copy may hold its code
  }
  registry = std::move(trial);
  // The handle stays open: the styles' code lives in the library.
  return {};
}

}  // namespace

const PluginFingerprint& plugin_fingerprint() {
  static const PluginFingerprint f = TSUN_PLUGIN_FINGERPRINT;
  return f;
}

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

void load_style_plugins(const std::vector<std::string>& folders, StyleRegistry& registry,
                        const Log& log) {
  for (const std::string& folder : folders) {
    if (!fs::is_directory(folder)) throw InputError({folder, 0, 0}, "plugin folder does not exist");
    std::error_code ec;
    const fs::path real = fs::canonical(folder, ec);
    if (std::string why = ec ? "cannot resolve its path" : unsafe_because(real); !why.empty()) {
      log.warning(fmt::format("{}: plugin folder {}; skipping its plugins", folder, why));
      continue;
    }
    std::vector<std::string> libraries;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".so") libraries.push_back(e.path().string());
    std::sort(libraries.begin(), libraries.end());
    for (const std::string& file : libraries)
      if (std::string why = load_one(file, registry); !why.empty())
        log.warning(fmt::format("{}: plugin skipped: {}", file, why));
  }
}

}  // namespace tsun
