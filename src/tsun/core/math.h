// Vector types: Imath's (the OpenEXR family's), so matrices go into EXR headers unchanged.
#pragma once
#include <Imath/ImathBox.h>
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

namespace tsun {
using V2f = Imath::V2f;
using V2d = Imath::V2d;
using V3f = Imath::V3f;
using V3d = Imath::V3d;
using M33d = Imath::M33d;
using M44d = Imath::M44d;
using Box3f = Imath::Box3f;

inline V3d to_d(const V3f& v) {
  return V3d(v.x, v.y, v.z);
}

// Lengths on the picture (stroke widths and spacing, the paper's grain, the diffusion's reach)
// are given for a frame this many lines high; a frame of `lines` scales them by picture_scale.
constexpr double kReferenceLines = 1080;
inline double picture_scale(int lines) {
  return lines / kReferenceLines;
}
}  // namespace tsun
