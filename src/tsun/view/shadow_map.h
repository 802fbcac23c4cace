// Where the sun does not reach (thesis 7.1 shades by the light; a painter darkens the rock that
// turns from it and the clefts it cannot see into): the terrain seen from the light, as a grid of
// depths along the light's direction. Made once per shot, since the light does not move, so a
// shadow stays put on the rock from frame to frame.
#pragma once
#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

class ShadowMap {
 public:
  // `towards_light` need not be unit; `size` cells along the longer side of the terrain as the
  // light sees it.
  ShadowMap(const TriangleMesh& mesh, const V3d& towards_light, int size = 2048);

  // How much of the light reaches a world point on a surface with unit normal n, in [0, 1]: the
  // share of the 3x3 cells around it that see it (a soft edge).
  double lit(const V3d& point, const V3d& normal) const;

 private:
  V3d right_, up_, towards_;  // the light's frame: towards_ points at the light
  double u0_, v0_, cell_;     // grid origin and cell size, in the light's frame
  Grid<float> depth_;  // largest height along towards_ seen in each cell (the surface the light hits)
};

}  // namespace tsun
