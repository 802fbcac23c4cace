// The paper a scene or strokes file asks for: a preset and any of its parameters (`paper:`),
// the sheet's seed, and how the ink diffuses in it (`diffusion:`).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tsun/core/yaml_reader.h"
#include "tsun/paper/diffusion.h"
#include "tsun/paper/paper_params.h"

namespace tsun {

struct PaperSetup {
  std::string preset;  // the preset's name or file
  ParamSet paper;      // every paper parameter: the preset's, then the file's own
  uint64_t seed = 1;   // the sheet's fibres, absorbency and holes
  ParamSet diffusion;  // every diffusion parameter

  PaperParams params() const { return paper_params_from(paper); }
  DiffusionSettings diffusion_settings() const { return diffusion_settings_from(diffusion); }
};

// Reads `paper:` and `diffusion:` from a file's root map (either may be absent). Keys of
// `paper:` listed in `also` are allowed and left to the caller.
PaperSetup read_paper_setup(const YamlReader& reader, const YAML::Node& root,
                            const std::string& base_folder, const std::vector<std::string>& also);

}  // namespace tsun
