// What the camera sees of the terrain, per pixel (thesis 7.1): which face, how far, which way
// it faces, and the shaded, fogged luminance that sets the ink tone.
#pragma once
#include <cstdint>

#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/scene/camera.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

struct Shading {
  V3d light_direction{-0.5, 0.8, 0.6};  // towards the light, any length
  double intensity = 0.75;
  double ambient = 0.3;
  bool fog = true;
  double fog_start = 0;
  double fog_half_distance = 1e30;  // metres past fog_start where half the tone is fog
  double fog_luminance = 1.0;
  double background_luminance = 1.0;  // where no terrain is: bare paper
};

// The luminance map's value (7.1) for a surface with normal n (unit) seen from `distance`.
double shaded_luminance(const Shading& s, const V3d& n, double distance);

struct ViewBuffers {
  Grid<int32_t> face;     // triangle index, -1 where there is no terrain
  Grid<float> depth;      // distance from the camera, +inf where there is no terrain
  Grid<V3f> normal;       // world-space shading normal (zero where there is no terrain)
  Grid<float> luminance;  // [0, 1], shaded and fogged
};

// Rasterises the mesh and shades it. Parallel over bands of rows; each pixel's winner is the
// nearest triangle with ties to the lower face index, so the result is the same for any
// thread count.
ViewBuffers render_view(const TriangleMesh& mesh, const ViewCamera& camera, const Shading& shading);

// Only the face-id rasteriser, for tests and benchmarks of it alone.
Grid<int32_t> rasterise_faces(const TriangleMesh& mesh, const ViewCamera& camera);

}  // namespace tsun
