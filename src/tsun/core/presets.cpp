#include "tsun/core/presets.h"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "tsun/core/config_path.h"
#include "tsun/core/yaml_reader.h"

namespace tsun {
namespace fs = std::filesystem;

Preset load_preset(const PresetKind& kind, const std::string& file) {
  YAML::Node root = load_yaml_file(file, kind.what);
  YamlReader r(file);
  Preset preset;
  preset.name = fs::path(file).stem().string();
  preset.file = file;
  preset.params = defaults_of(kind.decls);
  r.params(root, "", kind.decls, "a " + kind.what, preset.params, {"summary"});
  if (root["summary"]) preset.summary = r.string(root["summary"], "summary");
  return preset;
}

std::vector<Preset> shipped_presets(const PresetKind& kind) {
  std::vector<Preset> out;
  std::string folder = find_config_folder(kind.folder);
  if (folder.empty()) return out;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) out.push_back(load_preset(kind, f));
  return out;
}

Preset find_preset(const PresetKind& kind, const std::string& name, const std::string& base,
                   const SourceLocation& where) {
  if (fs::path(name).extension() == ".yaml") {
    fs::path p(name);
    if (p.is_relative()) p = fs::path(base) / p;
    std::error_code ec;  // a name the file system refuses (too long) is not there either
    if (!fs::exists(p, ec))
      throw InputError(where, fmt::format("no {} file '{}'", kind.what, p.string()));
    return load_preset(kind, p.lexically_normal().string());
  }
  std::string file = find_config_file(kind.folder + "/" + name + ".yaml");
  if (file.empty()) {
    std::vector<std::string> names;
    for (const Preset& p : shipped_presets(kind)) names.push_back(p.name);
    throw InputError(where, fmt::format("no {} '{}' (shipped: {}; or give a .yaml file)", kind.what,
                                        name, join(names)));
  }
  return load_preset(kind, file);
}

namespace {

ParamSet read_map(const YamlReader& r, const YAML::Node& n, const std::string& path,
                  const PresetKind& kind, const std::string& folder, const ParamSet* base,
                  const std::vector<std::string>& also) {
  if (!n.IsMap()) r.fail(n, path, fmt::format("{} must be a map", path));
  ParamSet params = n["preset"] ? find_preset(kind, r.string(n["preset"], path + ".preset"), folder,
                                              r.where(n["preset"], path + ".preset"))
                                      .params
                    : base ? *base
                           : find_preset(kind, kind.fallback, folder, {}).params;
  std::vector<std::string> skip = also;
  skip.push_back("preset");
  r.params(n, path, kind.decls, path, params, skip);
  return params;
}

}  // namespace

ParamSet read_preset_map(const YamlReader& r, const YAML::Node& n, const std::string& path,
                         const PresetKind& kind, const std::string& folder, const ParamSet& base,
                         const std::vector<std::string>& also) {
  return read_map(r, n, path, kind, folder, &base, also);
}

ParamSet read_preset_map(const YamlReader& r, const YAML::Node& n, const std::string& path,
                         const PresetKind& kind, const std::string& folder,
                         const std::vector<std::string>& also) {
  return read_map(r, n, path, kind, folder, nullptr, also);
}

}  // namespace tsun
