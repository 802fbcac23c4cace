// Brush presets: YAML files of brush parameters (config/brushes/<name>.yaml, or any file a
// scene names by path), with a one-line summary. `tsun brushes` lists them.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/error.h"
#include "tsun/core/params.h"

namespace tsun {

struct BrushPreset {
  std::string name;     // file stem
  std::string summary;  // one line
  std::string file;
  ParamSet params;  // every brush parameter: the defaults overlaid with the file's
};

// Reads one preset file; bad keys or values throw InputError at their line and column.
BrushPreset load_brush_preset(const std::string& file);

// A preset by name (a shipped one) or by path (ends in .yaml; relative to `base_folder`).
// `where` is the place that named it, for the error when there is no such preset.
BrushPreset find_brush_preset(const std::string& name_or_path, const std::string& base_folder,
                              const SourceLocation& where);

// The shipped presets, by name.
std::vector<BrushPreset> shipped_brush_presets();

}  // namespace tsun
