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

}  // namespace tsun
