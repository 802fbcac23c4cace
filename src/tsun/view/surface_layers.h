// Debug layers of the surface analysis, for looking at it through the camera: every
// streamline projected (thesis Fig 7.11a) and the ridge faces.
#pragma once
#include "tsun/core/grid.h"
#include "tsun/scene/camera.h"
#include "tsun/surface/analysis.h"
#include "tsun/view/view_buffers.h"

namespace tsun {

// 1 along every visible streamline, 0 elsewhere.
Grid<float> draw_streamlines(const SurfaceAnalysis& surface, const TriangleMesh& mesh,
                             const ViewCamera& camera, const ViewBuffers& view);

// 1 where the visible face is a ridge face.
Grid<float> ridge_map(const SurfaceAnalysis& surface, const ViewBuffers& view);

}  // namespace tsun
