#include "output_paths.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>

#include "tsun/core/error.h"

namespace fs = std::filesystem;

namespace tsun {

void check_folder(const std::string& path, const char* what) {
  fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw InputError(
        fmt::format("{} folder '{}' does not exist (create it first)", what, folder.string()));
  // Not the user's input but the machine's state (exit 1), found before any work is done.
  const std::string f = folder.empty() ? "." : folder.string();
  if (::access(f.c_str(), W_OK | X_OK) != 0)
    throw Failure(fmt::format("{}: cannot write to the {} folder '{}': {}", path, what, f,
                              std::strerror(errno)));
}

void refuse_to_overwrite(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) return;
  std::error_code ec;
  // An output that does not exist yet is no input; one that does is compared by what it is
  // (fs::equivalent follows links on both sides: a symlink to the scene is the scene).
  if (!fs::exists(output, ec)) return;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    std::error_code eq;
    if (fs::equivalent(output, input, eq) && !eq)
      throw InputError(fmt::format(
          "output '{}' is an input of this command ({}); refusing to overwrite it", output, input));
  }
}

std::vector<std::string> scene_inputs(const Scene& scene) {
  std::vector<std::string> out{scene.file, scene.terrain.source, scene.camera.track.file,
                               scene.brush.preset, scene.paper.preset};
  // Any string parameter naming an existing file (masks, preset files) was read too.
  auto strings_of = [&](const ParamSet& p) {
    for (const auto& [name, value] : p.values())
      if (const std::string* s = std::get_if<std::string>(&value); s && !s->empty()) {
        std::error_code ec;
        if (fs::is_regular_file(*s, ec)) out.push_back(*s);
      }
  };
  for (const StyleInstance& s : scene.styles) strings_of(s.params), strings_of(s.brush);
  strings_of(scene.brush.params);
  strings_of(scene.paper.paper);
  return out;
}

void check_image_outputs(const std::string& exr, const std::string& preview,
                         const std::string& stats, const std::vector<std::string>& inputs) {
  if (fs::path(exr).extension() != ".exr")
    throw InputError(fmt::format("output '{}' must end in .exr", exr));
  check_folder(exr, "output");
  if (!preview.empty()) check_folder(preview, "preview");
  if (!stats.empty()) check_folder(stats, "stats");
  for (const std::string& out : {exr, preview, stats}) refuse_to_overwrite(out, inputs);
}

}  // namespace tsun
