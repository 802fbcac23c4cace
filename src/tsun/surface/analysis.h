// The surface analysis of thesis 7.3, once per terrain: a gravity-biased direction field on
// the faces, one streamline per face, the ridge faces, and a level-of-detail rank per
// streamline. Styles read it every frame; `tsun prepare` caches it.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tsun/core/math.h"
#include "tsun/core/params.h"
#include "tsun/surface/topology.h"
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
  // One streamline per face, seeded at its centroid. Its points are not kept (at a few dozen
  // a face they were most of a dense terrain's memory and cache): trace_streamline walks it
  // again, to the same points, for the few a frame draws.
  std::vector<uint32_t> point_count;  // points of streamline s, its seed included
  std::vector<uint32_t> crossed;      // segment(S): faces each streamline passes through
  std::vector<uint8_t> level;         // level of detail: drawn when level <= the camera's level
  // What a streamline is walked through: the mesh's topology and the faces around each vertex,
  // and per face how the field moves its barycentric coordinates (from the field and the
  // mesh; prepare_tracing remakes it after a cache is read).
  MeshTopology topology;
  std::vector<uint32_t> vertex_face_start, vertex_faces;
  std::vector<std::array<float, 3>> field_rates;
  int max_segments = 400;
  // The level-of-detail grid: level k has 2^k x 2^k cells over [lod_min, lod_min + lod_size]
  // in x and z.
  V2f lod_min;
  float lod_size = 1;
  int lod_levels = 0;
  double average_segments = 0;  // AVG(S)
  int smoothing_passes = 0;
  size_t skipped_faces = 0;  // left out by the topology (non-manifold, degenerate)
  size_t streamline_count() const { return point_count.size(); }
  uint32_t segments(size_t s) const { return crossed[s]; }
};

// `progress`, when given, hears the share of the work done, rising from 0 to 1, one call at a
// time (from whichever thread finished that part).
using AnalysisProgress = std::function<void(double done)>;
SurfaceAnalysis analyse_surface(const TriangleMesh& mesh, const SurfaceParams& params,
                                const AnalysisProgress& progress = {});

// The faces around each vertex and the field's rates, from the mesh the analysis was made on
// (after read_surface_cache, which keeps neither).
void prepare_tracing(SurfaceAnalysis& a, const TriangleMesh& mesh);

// Streamline s's points, its seed (streamline_seed) first: bit for bit the same on every call.
void trace_streamline(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s,
                      std::vector<V3f>& points);
std::vector<V3f> trace_streamline(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s);
// Streamline s's seed: the centroid of face s.
V3f streamline_seed(const TriangleMesh& mesh, size_t s);

// Whether streamline s is drawn from a camera (thesis 7.3.3): its seed's distance sets the
// finest level shown, so that streamlines fall about `spacing_pixels` apart on screen. Closer
// cameras show every streamline a farther one did, and more. `extra_levels` shows finer
// levels still (each level up to four times the streamlines).
bool lod_selects(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s,
                 const ViewCamera& camera, double spacing_pixels, double extra_levels = 0);
// The finest level a camera shows at streamline s's seed (lod_selects: level[s] <= this +
// extra_levels). Above lod_levels the surface has no finer streamlines to show.
double lod_camera_level(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s,
                        const ViewCamera& camera, double spacing_pixels);

}  // namespace tsun
