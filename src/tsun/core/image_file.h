// Images that tsun reads (height maps, masks, pictures), opened with the reader their extension
// names and no other: OpenImageIO's ImageInput::open falls back to every reader it has, so a
// crafted `.png` could be parsed as PSD, DPX or anything else OIIO knows.
#pragma once
#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

namespace tsun {

// Opens `path` with the reader of its extension. Throws InputError naming the file and `what`
// ("height map", "mask") when no reader has that extension, when the content is not in that
// format (say so), or when it cannot be opened.
std::unique_ptr<OIIO::ImageInput> open_image_file(const std::string& path, const std::string& what);

}  // namespace tsun
