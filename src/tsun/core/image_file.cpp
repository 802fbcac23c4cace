#include "tsun/core/image_file.h"

#include <fmt/format.h>

#include "tsun/core/error.h"
#include "tsun/core/path.h"

namespace tsun {

std::unique_ptr<OIIO::ImageInput> open_image_file(const std::string& path,
                                                  const std::string& what) {
  const SourceLocation file{path, 0, 0};
  // ImageInput::create(path) looks at the content when the extension's reader does not like it
  // (seen with OIIO 2.4: a TIFF named .png comes back as a TIFF reader), so the reader is made
  // from the format name that the extension maps to.
  const std::string dotted = lower_extension(path);
  const std::string ext = dotted.empty() ? dotted : dotted.substr(1);
  std::string format;
  for (const auto& [name, extensions] : OIIO::get_extension_map())
    for (const std::string& e : extensions)
      if (format.empty() && e == ext) format = name;
  std::unique_ptr<OIIO::ImageInput> in =
      format.empty() ? nullptr : OIIO::ImageInput::create(format);
  if (!in) {
    OIIO::geterror();  // taken, so OIIO does not print it at exit
    throw InputError(file, fmt::format("cannot read {}: no image reader for '{}'", what, dotted));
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
