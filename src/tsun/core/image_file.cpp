#include "tsun/core/image_file.h"

#include <fmt/format.h>

#include "tsun/core/error.h"
#include "tsun/core/path.h"

namespace tsun {

namespace {

// libpng follows a chunk's declared length before it checks it against the file (a 185-byte
// PNG kept it busy past a 20 s timeout, found by fuzzing): walk the chunks first, each within
// the file.
void check_png_chunks(const std::string& path, const SourceLocation& file,
                      const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0) return;  // valid_file says
  for (size_t at = 8; at + 8 <= bytes.size();) {
    const auto byte = [&](size_t i) { return uint32_t(uint8_t(bytes[at + i])); };
    const uint64_t length = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
    const std::string type = bytes.substr(at + 4, 4);
    if (length > 0x7fffffffu || at + 12 + length > bytes.size())
      throw InputError(file, fmt::format("cannot read {}: PNG chunk '{}' at byte {} declares {} "
                                         "bytes, past the end of the file (truncated or corrupt)",
                                         what, type, at, length));
    if (type == "IEND") return;
    at += 12 + length;
  }
}

}  // namespace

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
  if (std::string(in->format_name()) == "png") check_png_chunks(path, file, what);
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
