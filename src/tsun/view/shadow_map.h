// Where the sun does not reach (thesis 7.1 shades by the light; a painter darkens the rock that
// turns from it and the clefts it cannot see into): the terrain seen from the light, as a grid of
// depths along the light's direction. Made once per shot, since the light does not move, so a
// shadow stays put on the rock from frame to frame.
#pragma once
#include <utility>

#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

// Cells along the longer side of the terrain as the light sees it, for a shot's map.
constexpr int kShadowMapSize = 2048;

class ShadowMap {
 public:
  // `towards_light` need not be unit; `size` cells along the longer side of the terrain as the
  // light sees it.
  ShadowMap(const TriangleMesh& mesh, const V3d& towards_light, int size = kShadowMapSize);

  // How much of the light reaches a world point on a surface with unit normal n, in [0, 1]: the
  // share of the 3x3 cells around it that see it (a soft edge).
  double lit(const V3d& point, const V3d& normal) const;

  // What the map is made of, to keep it on disk and read it back (shadow_cache.h): the light's
  // frame, the grid's origin and cell, and the depths.
  struct Frame {
    V3d right, up, towards;
    double u0, v0, cell;
  };
  Frame frame() const { return {right_, up_, towards_, u0_, v0_, cell_}; }
  const Grid<float>& depths() const { return depth_; }
  ShadowMap(const Frame& f, Grid<float> depths)
      : right_(f.right),
        up_(f.up),
        towards_(f.towards),
        u0_(f.u0),
        v0_(f.v0),
        cell_(f.cell),
        depth_(std::move(depths)) {}

 private:
  V3d right_, up_, towards_;  // the light's frame: towards_ points at the light
  double u0_, v0_, cell_;     // grid origin and cell size, in the light's frame
  Grid<float>
      depth_;  // largest height along towards_ seen in each cell (the surface the light hits)
};

}  // namespace tsun
