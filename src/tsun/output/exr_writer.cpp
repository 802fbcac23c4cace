#include "tsun/output/exr_writer.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "tsun/core/error.h"
#include "tsun/core/path.h"
#include "tsun/output/atomic_file.h"
#include "tsun/output/colour.h"
#include "tsun/version.h"

namespace tsun {

namespace {
Imath::M44f to_float(const M44d& m) {
  Imath::M44f f;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) f[i][j] = float(m[i][j]);
  return f;
}

std::string format_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return "png";
  if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
  throw InputError(fmt::format("{}: a preview must be .png, .jpg or .jpeg", path));
}
}  // namespace

void write_exr(const std::string& path, int width, int height,
               const std::vector<ExrChannel>& channels, const ExrHeader& h,
               const std::vector<ExrChannelGroup>& groups) {
  size_t grouped = 0;
  for (const ExrChannelGroup& g : groups) grouped += g.names.size();
  OIIO::ImageSpec spec(width, height, int(channels.size() + grouped), OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  for (const ExrChannel& c : channels) spec.channelnames.push_back(c.name);
  for (const ExrChannelGroup& g : groups)
    for (const std::string& name : g.names) spec.channelnames.push_back(name);
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  for (size_t i = 0; i < channels.size(); ++i) {
    if (channels[i].name == "A") spec.alpha_channel = int(i);
    if (channels[i].name == "depth.Z") spec.z_channel = int(i);
  }
  spec.attribute("compression", h.compression);
  // OIIO 2.4 does not store oiio:ColorSpace in EXR: record the space ourselves.
  spec.attribute("tsun:colorSpace", h.colour_space);
  spec.attribute("colorSpace", h.colour_space);
  spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8),
                 h.chromaticities.data());
  spec.attribute("tsun:paperColor",
                 OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::VEC3, OIIO::TypeDesc::COLOR),
                 &h.paper_rgb);
  spec.attribute("tsun:inkColor",
                 OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::VEC3, OIIO::TypeDesc::COLOR),
                 &h.ink_rgb);
  if (h.has_camera) {
    Imath::M44f w2c = to_float(h.world_to_camera), w2n = to_float(h.world_to_ndc);
    spec.attribute("worldtocamera", OIIO::TypeMatrix, &w2c);
    spec.attribute("worldtoscreen", OIIO::TypeMatrix, &w2n);
  }
  spec.attribute("tsun:frame", h.frame);
  if (!h.ink_layers.empty()) {
    std::string list;
    for (const std::string& l : h.ink_layers) list += (list.empty() ? "" : ",") + l;
    spec.attribute("tsun:inkLayers", list);
  }
  spec.attribute("tsun:version", TSUN_VERSION);
  spec.attribute("tsun:sceneHash", h.scene_hash);
  spec.attribute("tsun:sceneFile", h.scene_file);
  spec.attribute("Software", fmt::format("tsun {}", TSUN_VERSION));
  for (const auto& [name, value] : h.string_attributes) spec.attribute(name, value);

  // Interleaved a strip of rows at a time: the whole frame interleaved would be another copy of
  // every channel (400 MB at 1080p with the Cryptomatte layers). 64 rows are whole blocks of
  // most EXR compressions (16 or 32 rows; OpenEXR gathers DWAB's 256), so OpenEXR still
  // compresses them in parallel, and with the 36 Cryptomatte channels a strip (30 MB at 1080p)
  // stays nearer the caches than 128 rows: the four-style 1080p frame's write with all three
  // mattes 3.07-3.38 s at 128 rows, 2.76-2.98 s at 64 and 3.02-3.06 s at 32 (three alternating
  // runs); without mattes the same.
  constexpr int kStrip = 64;
  const size_t plain = channels.size(), nc = plain + grouped;
  std::vector<float> strip(size_t(width) * std::min(height, kStrip) * nc);
  write_atomically(path, [&](const std::string& tmp) {
    // The writer is chosen by name: the temporary's extension says nothing.
    auto out = OIIO::ImageOutput::create("openexr");
    if (!out) throw Failure("OpenImageIO has no OpenEXR writer");
    bool ok = out->open(tmp, spec);
    for (int y0 = 0; ok && y0 < height; y0 += kStrip) {
      const int y1 = std::min(height, y0 + kStrip);
      const size_t first = size_t(y0) * width;
      tbb::parallel_for(y0, y1, [&](int y) {
        const size_t row = size_t(y - y0) * width;
        for (size_t i = row; i < row + size_t(width); ++i)
          for (size_t c = 0; c < plain; ++c)
            strip[i * nc + c] =
                channels[c].pixels ? channels[c].pixels[first + i] : channels[c].constant;
        size_t c = plain;
        for (const ExrChannelGroup& g : groups) {
          g.fill(y, y + 1, &strip[row * nc + c], nc);
          c += g.names.size();
        }
      });
      ok = out->write_scanlines(y0, y1, 0, OIIO::TypeDesc::FLOAT, strip.data());
    }
    if (!ok || !out->close())
      throw Failure(fmt::format("{}: cannot write EXR: {}", path, out->geterror()));
  });
}

std::vector<unsigned char> encode_preview(const std::string& path, int width, int height,
                                          const float* r, const float* g, const float* b,
                                          const ColourManager& colour) {
  const std::string format = format_for(path);
  OIIO::ImageSpec out_spec(width, height, 3, OIIO::TypeDesc::UINT8);
  out_spec.attribute("oiio:ColorSpace", "sRGB");
  if (format == "jpeg") out_spec.attribute("Compression", "jpeg:92");
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  void* proxy = &memory;
  out_spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw Failure(fmt::format("OpenImageIO has no {} writer", format));
  // A strip of rows at a time, interleaved, to the display and to the encoder, which takes
  // rows in order: the whole frame interleaved was a fresh 25 MB at 1080p, read three times.
  constexpr int kRows = 16;
  std::vector<float> rgb;
  bool ok = out->open(path, out_spec);
  for (int y0 = 0; ok && y0 < height; y0 += kRows) {
    const int y1 = std::min(height, y0 + kRows);
    const size_t first = size_t(y0) * width, pixels = size_t(y1 - y0) * width;
    rgb.resize(pixels * 3);
    for (size_t i = 0; i < pixels; ++i) {
      rgb[i * 3] = r[first + i];
      rgb[i * 3 + 1] = g[first + i];
      rgb[i * 3 + 2] = b[first + i];
    }
    colour.working_to_display(rgb);
    ok = out->write_scanlines(y0, y1, 0, OIIO::TypeDesc::FLOAT, rgb.data());
  }
  if (!ok || !out->close())
    throw Failure(fmt::format("{}: cannot write preview: {}", path, out->geterror()));
  return bytes;
}

void write_preview_file(const std::string& path, const std::vector<unsigned char>& bytes) {
  write_atomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    const bool ok = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if ((f && std::fclose(f) != 0) || !ok)
      throw Failure(fmt::format("{}: cannot write preview: {}", path, std::strerror(errno)));
  });
}

void write_preview(const std::string& path, int width, int height, const float* r, const float* g,
                   const float* b, const ColourManager& colour) {
  write_preview_file(path, encode_preview(path, width, height, r, g, b, colour));
}

}  // namespace tsun
