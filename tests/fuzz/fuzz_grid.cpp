// Height maps (PNG, TIFF, EXR through OpenImageIO) and ESRI ASCII grids.
#include <OpenImageIO/imageio.h>

#include "fuzz_input.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* kExt[] = {".asc", ".png", ".tif", ".exr"};
  const size_t k = tsun::fuzz::pick(data, size, 4);
  OIIO::attribute("limits:imagesize_MB", 512);  // as tsun's main sets it (lower: fuzz memory)
  tsun::TerrainSettings t;
  t.source = tsun::fuzz::as_file(data, size, kExt[k]);
  t.max_memory_mb = 512;
  tsun::fuzz::expect_only_input_errors([&] {
    if (k == 0)
      tsun::read_ascii_grid(t, tsun::Log());
    else
      tsun::read_height_map(t, tsun::Log());
  });
  OIIO::geterror();
  return 0;
}
