#include "tsun/core/path.h"

#include <cctype>
#include <filesystem>

namespace tsun {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace tsun
