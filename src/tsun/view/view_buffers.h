// What the camera sees of the terrain, per pixel (thesis 7.1): which face, how far, which way
// it faces, and the shaded, fogged luminance that sets the ink tone.
#pragma once
#include <cstdint>
#include <memory>

#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/scene/camera.h"
#include "tsun/terrain/mesh.h"
#include "tsun/view/shadow_map.h"

namespace tsun {

struct Shading {
  V3d light_direction{-0.7, 0.55, 0.2};  // towards the light, any length
  double intensity = 0.95;
  double ambient = 0.12;
  std::shared_ptr<const ShadowMap> shadow;  // cast shadows; none when null
  // The light's range in view, as a painter sets values: direct light at or below `direct_low`
  // shades as ambient alone, at or above `direct_high` as the full sun, linear between.
  double direct_low = 0, direct_high = 1;
  bool fog = true;
  double fog_start = 0;
  double fog_half_distance = 1e30;  // metres past fog_start where half the tone is fog
  double fog_luminance = 1.0;
  double background_luminance = 1.0;  // where no terrain is: bare paper
};

// The share of the tone the fog takes at a distance from the camera, in [0, 1) (0 without fog).
double fog_fraction(const Shading& s, double distance);

// The sun's share at a surface point with normal n (unit): n . l where the light reaches, before
// the light's range is applied.
double direct_light(const Shading& s, const V3d& point, const V3d& n);

// The luminance map's value (7.1) at a surface point with normal n (unit) seen from `distance`:
// ambient plus the sun where it reaches, then fogged towards the fog's tone.
double shaded_luminance(const Shading& s, const V3d& point, const V3d& n, double distance);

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

// The same in two steps, for a caller whose shading depends on the view (the default mist spans
// the depths it shows): the faces, depths and normals, then the luminance map from them.
ViewBuffers trace_view(const TriangleMesh& mesh, const ViewCamera& camera);
void shade_view(ViewBuffers& view, const ViewCamera& camera, const Shading& shading);

// Only the face-id rasteriser, for tests and benchmarks of it alone.
Grid<int32_t> rasterise_faces(const TriangleMesh& mesh, const ViewCamera& camera);

}  // namespace tsun
