// A shot, as read from a scene file: everything a frame needs except the terrain's geometry.
// Lengths in metres, Y up, gravity (0, -1, 0). Colours as the artist picked them (sRGB-encoded).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsun/core/error.h"
#include "tsun/core/math.h"
#include "tsun/core/params.h"
#include "tsun/core/yaml_reader.h"
#include "tsun/paper/paper_setup.h"
#include "tsun/scene/camera_file.h"

namespace tsun {

class StyleRegistry;
class TerrainReaderRegistry;

enum class UpAxis { Y, Z };
enum class SubdivisionScheme { Auto, Loop, Catmark };

struct TerrainSettings {
  std::string source;               // resolved: relative paths are taken from the scene's folder
  SourceLocation source_location;   // where the scene named it, for errors about the file
  std::optional<double> cell_size;  // metres between samples; grids default to 1 or the file's
  double height_scale = 1.0;        // stored value times this = metres
  UpAxis up = UpAxis::Y;            // for meshes
  std::optional<double> nodata;     // height-map sample value that means "no data"
  int subdivision_level = 0;
  SubdivisionScheme subdivision_scheme = SubdivisionScheme::Auto;
  double subdivision_max_memory_mb = 8192;
  double max_memory_mb = 8192;  // refuse a height grid whose mesh is predicted bigger
};

struct CameraKey {
  double frame = 1;
  V3d position;
  V3d look_at;
  double fov = 40;  // vertical, degrees
  SourceLocation where;
};

struct CameraSettings {
  std::vector<CameraKey> keys;  // empty: frame the whole terrain (or follow the file)
  CameraTrack track;            // from camera.file: one pose per frame
  SourceLocation file_where;    // where the scene names the file
};

struct LightSettings {
  // Towards the light. By default a painter's light, from the camera of the scene's first frame:
  // low, from the upper left of the picture and a little behind the mountains, so the rock
  // facing the viewer is half in shade and the texture has dark rock to gather on.
  std::optional<V3d> direction;
  double intensity = 0.95;
  double ambient = 0.12;
  bool shadows = true;  // the terrain casts shadows on itself
  // Stretch the light's range over the terrain in view, frame by frame (see Shot::shading):
  // the faces most turned from the light dark, the most lit white, as a painter sets values.
  bool stretch = true;
};

struct FogSettings {
  bool enabled = true;
  double start = 0;  // metres from the camera where fog begins
  // Metres past start where half the tone is fog. When it is not given, the mist spans the
  // terrain in view instead: it begins past the nearer half of it (or at `start`, if farther)
  // and takes two thirds of the tone at its farthest tenth: the far plane is mist from anywhere.
  std::optional<double> half_distance;
  double luminance = 1.0;  // the fog's tone: 1 = bare paper
};

// A band of mist: bare paper between the planes of a painting. Ink fades out on the terrain
// between `from` and `to` metres from the camera and below `below` metres of height, over
// `soft` metres at each edge.
struct MistBand {
  double from = 0, to = 0;
  double below = 1e30;
  double soft = 0;
  double density = 1;  // 1: bare paper in the band's heart
};

struct BrushSettings {
  std::string preset;  // a shipped preset (config/brushes/) or a .yaml file
  std::array<double, 3> ink_color{0.06, 0.055, 0.05};  // sRGB-encoded
  ParamSet params;  // every brush parameter: the preset's, then the scene's own values
};

struct RenderSettings {
  int width = 960;  // in pixels, with `scale` applied
  int height = 540;
  double scale = 1;  // render.scale: width and height as given times this (a proxy below 1)
  std::vector<int> frames{1};
  double max_memory_mb = 16384;           // refuse frame buffers bigger than this
  std::vector<std::string> debug_layers;  // "streamline" (streamline.Y), "ridge" (ridge.Y)
};

struct OutputSettings {
  std::string path;     // pattern; empty: <scene name>.####.exr in the current folder
  std::string preview;  // pattern of a PNG or JPEG; empty: none
  // zlib's fastest level: at 1080p 0.6% larger than zip's own level, its write 0.2-0.35 s
  // sooner, 1.1-1.2 s with the Cryptomatte mattes (docs/scene.md)
  std::string compression = "zip:1";
  // Cryptomatte types written into the frame ("style", "region", "stroke"); none by default.
  std::vector<std::string> cryptomatte;
};

struct StyleInstance {
  std::string style;
  std::string region;  // its name in the CryptoRegion matte (`region:`); empty: "<layer>/region"
  ParamSet params;
  ParamSet brush;  // the scene's brush, then this style's own `brush:` preset and values
  SourceLocation where;
};

struct Scene {
  std::string file;            // the scene file, or the terrain file when given bare
  std::string name;            // file stem, for default output names
  std::string canonical_text;  // the resolved scene as YAML, for the scene hash
  TerrainSettings terrain;
  CameraSettings camera;
  LightSettings light;
  FogSettings fog;
  std::vector<MistBand> mist;
  PaperSetup paper;  // paper: and diffusion:
  ParamSet surface;  // surface: the analysis of thesis 7.3 (surface_param_decls)
  BrushSettings brush;
  std::vector<StyleInstance> styles;
  RenderSettings render;
  OutputSettings output;
  uint64_t seed = 0;
};

// Reads a scene file, or makes the default scene around a bare terrain file. Applies the
// overrides, then checks every key: unknown keys, wrong types and out-of-range values throw
// InputError naming file, line and column (or the --set that gave the value).
Scene load_scene(const std::string& path, const std::vector<Override>& overrides,
                 const StyleRegistry& styles, const TerrainReaderRegistry& readers);

// Parses "a.b=value".
Override parse_override(const std::string& text);

}  // namespace tsun
