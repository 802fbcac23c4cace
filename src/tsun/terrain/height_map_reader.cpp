// Height maps through OpenImageIO: PNG (8/16 bit), TIFF (unsigned, int16, float; strips or
// tiles; GeoTIFF tags are ignored), EXR and anything else OIIO reads. Integer samples are taken
// as their stored value (0..65535), not normalised, then multiplied by terrain.height_scale.
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <tiffio.h>

#include <cmath>
#include <memory>

#include "tsun/core/image_file.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/height_grid.h"
#include "tsun/terrain/readers.h"

namespace tsun {

namespace {
constexpr long kMaxSamples = 400L * 1000 * 1000;  // beyond this a height map is surely wrong

// OpenImageIO 2.4 returns zeros, without an error, for the missing strips of a truncated
// compressed TIFF: a half-copied DEM would render as flat ground. libtiff says so when every
// strip or tile is decoded once; its messages are collected, not printed.
void check_tiff_complete(const std::string& path) {
  TIFFSetErrorHandler(nullptr);
  TIFFSetWarningHandler(nullptr);
  std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(path.c_str(), "r"), TIFFClose);
  if (!tif) throw InputError({path, 0, 0}, "cannot read height map: libtiff cannot open it");
  const bool tiled = TIFFIsTiled(tif.get());
  const tmsize_t size = tiled ? TIFFTileSize(tif.get()) : TIFFStripSize(tif.get());
  std::vector<unsigned char> buffer(size_t(std::max<tmsize_t>(size, 1)));
  const uint32_t count = tiled ? TIFFNumberOfTiles(tif.get()) : TIFFNumberOfStrips(tif.get());
  for (uint32_t i = 0; i < count; ++i) {
    tmsize_t got = tiled ? TIFFReadEncodedTile(tif.get(), i, buffer.data(), size)
                         : TIFFReadEncodedStrip(tif.get(), i, buffer.data(), size);
    if (got < 0)
      throw InputError({path, 0, 0},
                       fmt::format("cannot read height map: {} {} of {} is missing or "
                                   "corrupt (truncated file?)",
                                   tiled ? "tile" : "strip", i + 1, count));
  }
}
}  // namespace

TerrainData read_height_map(const TerrainSettings& t, const Log& log) {
  const SourceLocation file{t.source, 0, 0};
  auto in = open_image_file(t.source, "height map");
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 2 || spec.height < 2)
    throw InputError(file, fmt::format("a height map needs at least 2x2 samples, this one is {}x{}",
                                       spec.width, spec.height));
  if (long(spec.width) * spec.height > kMaxSamples)
    throw InputError(file, fmt::format("{}x{} samples is more than tsun accepts ({})", spec.width,
                                       spec.height, kMaxSamples));
  check_grid_budget(file, spec.width, spec.height, t.max_memory_mb);
  if (spec.nchannels > 2)
    log.warning(
        fmt::format("{}: has {} channels; using the first as height", t.source, spec.nchannels));

  // Read channel 0 in its own integer type when it has one, so values are not normalised.
  OIIO::TypeDesc type = spec.format;
  HeightGrid grid{spec.width, spec.height, std::vector<float>(size_t(spec.width) * spec.height)};
  bool ok = false;
  auto read_as = [&](auto sample) {
    using T = decltype(sample);
    std::vector<T> raw(grid.heights.size());
    ok = in->read_image(0, 0, 0, 1, OIIO::TypeDescFromC<T>::value(), raw.data());
    for (size_t i = 0; i < raw.size(); ++i) grid.heights[i] = float(raw[i]);
  };
  switch (type.basetype) {
    case OIIO::TypeDesc::UINT8:
      read_as(uint8_t());
      break;
    case OIIO::TypeDesc::INT8:
      read_as(char());
      break;
    case OIIO::TypeDesc::UINT16:
      read_as(uint16_t());
      break;
    case OIIO::TypeDesc::INT16:
      read_as(int16_t());
      break;
    case OIIO::TypeDesc::UINT32:
      read_as(uint32_t());
      break;
    case OIIO::TypeDesc::INT32:
      read_as(int32_t());
      break;
    default:
      read_as(float());
      break;
  }
  if (!ok) {
    std::string why = in->geterror();
    OIIO::geterror();  // drain the global copy too
    throw InputError(file, fmt::format("cannot read height map pixels (truncated or corrupt?): {}",
                                       why.empty() ? "unknown error" : why));
  }
  if (std::string(in->format_name()) == "tiff") check_tiff_complete(t.source);
  for (float& h : grid.heights) {
    if (t.nodata && h == float(*t.nodata))
      h = NAN;
    else if (std::isfinite(h))
      h = float(h * t.height_scale);
    else
      h = NAN;
  }
  TerrainData d;
  d.format = fmt::format("height map ({} {})", in->format_name(), type.c_str());
  d.grid_columns = grid.columns;
  d.grid_rows = grid.rows;
  d.cell_size = t.cell_size.value_or(1.0);
  d.mesh = grid_to_mesh(grid, d.cell_size, &d.nodata_samples);
  return d;
}

}  // namespace tsun
