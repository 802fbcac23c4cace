// Presets: YAML files of declared parameters with a one-line summary, shipped in
// config/<kind>/<name>.yaml (brushes, papers) or named by path in a scene. `tsun brushes` and
// `tsun papers` list them.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/error.h"
#include "tsun/core/params.h"
#include "tsun/core/yaml_fwd.h"

namespace tsun {

// One kind of preset: its folder under config/ and the parameters its files may set.
struct PresetKind {
  std::string folder;  // "brushes"
  std::string what;    // "brush preset", for messages
  const std::vector<ParamDecl>& decls;
  std::string fallback;  // the preset used where a file names none ("mixed")
};

struct Preset {
  std::string name;     // file stem
  std::string summary;  // one line
  std::string file;
  ParamSet params;  // every declared parameter: the defaults overlaid with the file's
};

// Reads one preset file; bad keys or values throw InputError at their line and column.
Preset load_preset(const PresetKind& kind, const std::string& file);

// A preset by name (a shipped one) or by path (ends in .yaml; relative to `base_folder`).
// `where` is the place that named it, for the error when there is no such preset.
Preset find_preset(const PresetKind& kind, const std::string& name_or_path,
                   const std::string& base_folder, const SourceLocation& where);

// The shipped presets of a kind, by name.
std::vector<Preset> shipped_presets(const PresetKind& kind);

class YamlReader;

// A map that may name a `preset` and set any of the kind's parameters beside it: the preset's
// values (or `base` when it names none), then the map's own. Keys in `also` are allowed and
// left to the caller.
ParamSet read_preset_map(const YamlReader& reader, const YAML::Node& map, const std::string& path,
                         const PresetKind& kind, const std::string& base_folder,
                         const ParamSet& base, const std::vector<std::string>& also = {});

// The same with the kind's fallback preset as the base, read only when the map names none.
ParamSet read_preset_map(const YamlReader& reader, const YAML::Node& map, const std::string& path,
                         const PresetKind& kind, const std::string& base_folder,
                         const std::vector<std::string>& also = {});

}  // namespace tsun
