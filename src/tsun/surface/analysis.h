// The surface analysis of thesis 7.3, once per terrain: a gravity-biased direction field on
// the faces, one streamline per face, the ridge faces, and a level-of-detail rank per
// streamline. Styles read it every frame; `tsun prepare` caches it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tsun/core/math.h"
#include "tsun/core/params.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

class ViewCamera;

struct SurfaceParams {
  float alpha = 0.5f;       // t(F) = alpha G_ref + (1 - alpha)(t(P1) + t(P2) + t(P3))
  int smoothing = -1;       // passes of the vertex averaging; -1: AVG(S), as the thesis says
  int max_segments = 400;   // a streamline stops after crossing this many faces
  int ridge_threshold = 3;  // S_threshold: F is a ridge face when S_total(F) <= this
};

const std::vector<ParamDecl>& surface_param_decls();
SurfaceParams surface_params_from(const ParamSet& set);

struct SurfaceAnalysis {
  // Per face.
  std::vector<V3f> field;           // t(F), unit, in the face's plane; zero where undefined
  std::vector<uint32_t> crossings;  // S_total(F): streamlines passing through the face
  std::vector<uint8_t> ridge;       // 1 for ridge faces
  // One streamline per face, seeded at its centroid: points[start[f] .. start[f + 1]).
  std::vector<uint32_t> start;
  std::vector<V3f> points;
  std::vector<uint8_t> level;  // level of detail: drawn when level <= the camera's level
  // The level-of-detail grid: level k has 2^k x 2^k cells over [lod_min, lod_min + lod_size]
  // in x and z.
  V2f lod_min;
  float lod_size = 1;
  int lod_levels = 0;
  double average_segments = 0;  // AVG(S)
  int smoothing_passes = 0;
  size_t skipped_faces = 0;  // left out by the topology (non-manifold, degenerate)
  size_t streamline_count() const { return start.empty() ? 0 : start.size() - 1; }
  std::vector<uint32_t> crossed;  // segment(S): faces each streamline passes through
  uint32_t segments(size_t s) const { return crossed[s]; }
};

SurfaceAnalysis analyse_surface(const TriangleMesh& mesh, const SurfaceParams& params);

// Whether streamline s is drawn from a camera (thesis 7.3.3): its seed's distance sets the
// finest level shown, so that streamlines fall about `spacing_pixels` apart on screen. Closer
// cameras show every streamline a farther one did, and more. `extra_levels` shows finer
// levels still (each level up to four times the streamlines).
// `normal` is the seed face's unit normal (y up).
bool lod_selects(const SurfaceAnalysis& a, size_t s, const V3f& normal, const ViewCamera& camera,
                 double spacing_pixels, double extra_levels = 0);
// The finest level a camera shows at streamline s's seed (lod_selects: level[s] <= this +
// extra_levels). Above lod_levels the surface has no finer streamlines to show.
double lod_camera_level(const SurfaceAnalysis& a, size_t s, const V3f& normal,
                        const ViewCamera& camera, double spacing_pixels);

}  // namespace tsun
