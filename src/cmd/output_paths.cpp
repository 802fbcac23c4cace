#include "output_paths.h"

#include <fmt/format.h>

#include <filesystem>

#include "tsun/core/error.h"

namespace fs = std::filesystem;

namespace tsun {

void check_folder(const std::string& path, const char* what) {
  fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw InputError(
        fmt::format("{} folder '{}' does not exist (create it first)", what, folder.string()));
}

void refuse_to_overwrite(const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const std::string& input : inputs)
    if (!output.empty() && fs::exists(output) && fs::equivalent(output, input, ec))
      throw InputError(
          fmt::format("output '{}' is an input of this command; refusing to overwrite it", output));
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
