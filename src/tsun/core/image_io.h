// Every image tsun reads or writes goes through OpenImageIO, and Debian's OpenImageIO needs 260
// more shared libraries (OpenCV, GDAL, OpenVDB, FFmpeg, DCMTK ...), which take the dynamic
// loader 0.15-0.25 s to map, bind and construct: a third of an outline frame's farm task. So the
// code that calls OpenImageIO is built into a module of its own (tsun_image.so, in lib/tsun/
// beside bin/), which a command starts loading on a thread of its own as it starts
// (start_loading_image_io), while it reads its scene, its terrain (a cached one needs no image
// library) and paints its frame; the first image read or write waits for it (image_io).
//
// The module is the process's one, as OpenImageIO itself is: loaded once, never changed. Tests
// and benchmarks link the module's code in instead, and image_io() then uses that directly.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "tsun/core/grid.h"
#include "tsun/output/exr_writer.h"
#include "tsun/picture/picture.h"
#include "tsun/terrain/registry.h"

namespace tsun {

struct PaintingFile;
struct PictureStrokes;

// What the module does, each the function of the same name in the header beside it.
struct ImageIo {
  // terrain/readers.h: a height map (.png .tif .exr) as a grid of quads.
  TerrainData (*read_height_map)(const TerrainSettings& settings, const Log& log);
  // A style's mask: the image's first channel. Throws InputError naming the file.
  std::shared_ptr<const Grid<float>> (*read_mask)(const std::string& file);
  // picture/picture.h and picture/mesh_guide.h.
  Picture (*load_picture)(const std::string& path, const std::string& colour_space,
                          const ColourManager& colour);
  void (*write_mesh_guide)(const std::string& path, const PaintingFile& file,
                           const PictureStrokes& strokes);
  // output/exr_writer.h.
  void (*write_exr)(const std::string& path, int width, int height,
                    const std::vector<ExrChannel>& channels, const ExrHeader& header,
                    const std::vector<ExrChannelGroup>& groups);
  std::vector<unsigned char> (*encode_preview)(const std::string& path, int width, int height,
                                               const float* r, const float* g, const float* b,
                                               const ColourManager& colour);
  void (*write_preview_file)(const std::string& path, const std::vector<unsigned char>& bytes);
  // Whether a frame (an OpenEXR) or a preview on disk opens whole (--skip-existing).
  bool (*complete_exr)(const std::string& path);
  bool (*complete_preview)(const std::string& path);
  // `tsun info FILE` (cmd/info.h).
  int (*run_info)(const std::string& path);
  // OpenImageIO's and OpenEXR's own thread pools keep to `threads`, and absurd images are
  // refused before a decoder allocates them.
  void (*configure)(int threads);
};

// Throws Failure, naming the file, when the module is not where this executable looks for it: a
// command says so before its work.
void check_image_io();

// Starts loading the module on a thread of its own, unless it is loaded or loading (with one
// thread allowed, it is loaded by the first image read or write instead); OpenImageIO's
// and OpenEXR's own pools then keep to tsun's thread count (tbb::global_control's, which
// --threads sets; else the cores this process may run on).
void start_loading_image_io();

// The module, once loaded (started here if it was not). Throws Failure when it cannot be loaded
// (missing, or from another build of tsun), saying which file.
const ImageIo& image_io();

// How long the module took to load, on its own thread beside the command's work (0 while it is
// loading, or when linked in), and how long the command waited for it.
struct ImageIoTimes {
  double load_seconds = 0;
  double waited_seconds = 0;
};
ImageIoTimes image_io_times();

}  // namespace tsun

// The module's entry point: its functions, when `version` and `size` are this build's
// (TSUN_VERSION, sizeof(ImageIo)); else nothing.
extern "C" const tsun::ImageIo* tsun_image_io(const char* version, unsigned long size);
