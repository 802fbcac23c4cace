#include "tsun/paper/paper_setup.h"

#include <yaml-cpp/yaml.h>

namespace tsun {

PaperSetup read_paper_setup(const YamlReader& r, const YAML::Node& root, const std::string& folder,
                            const std::vector<std::string>& also) {
  PaperSetup setup;
  const YAML::Node paper = root["paper"] ? root["paper"] : YAML::Node(YAML::NodeType::Map);
  std::vector<std::string> allowed = also;
  allowed.push_back("seed");
  setup.paper = read_preset_map(r, paper, "paper", paper_presets(), folder, allowed);
  setup.preset =
      paper["preset"] ? r.string(paper["preset"], "paper.preset") : paper_presets().fallback;
  if (paper["seed"]) setup.seed = uint64_t(r.integer(paper["seed"], "paper.seed", 0, INT64_MAX));
  setup.diffusion = defaults_of(diffusion_param_decls());
  if (const YAML::Node d = root["diffusion"])
    r.params(d, "diffusion", diffusion_param_decls(), "diffusion", setup.diffusion);
  return setup;
}

}  // namespace tsun
