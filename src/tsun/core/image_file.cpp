#include "tsun/core/image_file.h"

#include <fmt/format.h>

#include "tsun/core/error.h"
#include "tsun/core/path.h"

namespace tsun {

std::unique_ptr<OIIO::ImageInput> open_image_file(const std::string& path,
                                                  const std::string& what) {
  const SourceLocation file{path, 0, 0};
  // create() without opening picks the reader by extension only.
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(path);
  if (!in) {
    std::string why = OIIO::geterror();  // taken, so OIIO does not print it at exit
    throw InputError(
        file, fmt::format("cannot read {}: no image reader for '{}'", what, lower_extension(path)));
  }
  if (!in->valid_file(path)) {
    OIIO::geterror();
    throw InputError(file, fmt::format("cannot read {}: the file is not a {} image (its content "
                                       "does not match its extension, or it is truncated)",
                                       what, in->format_name()));
  }
  OIIO::ImageSpec spec;
  if (!in->open(path, spec)) {
    std::string why = in->geterror();
    OIIO::geterror();
    throw InputError(file,
                     fmt::format("cannot read {}: {}", what, why.empty() ? "unknown error" : why));
  }
  return in;
}

}  // namespace tsun
