#include "tsun/brush/brush_presets.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "tsun/brush/brush_params.h"
#include "tsun/core/config_path.h"
#include "tsun/core/yaml_reader.h"

namespace tsun {
namespace fs = std::filesystem;

BrushPreset load_brush_preset(const std::string& file) {
  YAML::Node root = load_yaml_file(file, "brush preset");
  YamlReader r(file);
  BrushPreset preset;
  preset.name = fs::path(file).stem().string();
  preset.file = file;
  preset.params = defaults_of(brush_param_decls());
  r.params(root, "", brush_param_decls(), "a brush preset", preset.params, {"summary"});
  if (root["summary"]) preset.summary = r.string(root["summary"], "summary");
  return preset;
}

std::vector<BrushPreset> shipped_brush_presets() {
  std::vector<BrushPreset> out;
  std::string folder = find_config_folder("brushes");
  if (folder.empty()) return out;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) out.push_back(load_brush_preset(f));
  return out;
}

BrushPreset find_brush_preset(const std::string& name, const std::string& base,
                              const SourceLocation& where) {
  if (fs::path(name).extension() == ".yaml") {
    fs::path p(name);
    if (p.is_relative()) p = fs::path(base) / p;
    if (!fs::exists(p))
      throw InputError(where, fmt::format("no brush preset file '{}'", p.string()));
    return load_brush_preset(p.lexically_normal().string());
  }
  std::string file = find_config_file("brushes/" + name + ".yaml");
  if (file.empty()) {
    std::vector<std::string> names;
    for (const BrushPreset& p : shipped_brush_presets()) names.push_back(p.name);
    throw InputError(where, fmt::format("no brush preset '{}' (shipped: {}; or give a .yaml file)",
                                        name, join(names)));
  }
  return load_brush_preset(file);
}

}  // namespace tsun
