// Bands of mist (scene key `mist`): bare paper between the planes of a painting. The ink of every
// layer fades by the same factor at each pixel, after the diffusion, so the layers still add up
// to the painting and the paper shows through where the mist lies.
#pragma once
#include <vector>

#include "tsun/paper/canvas.h"
#include "tsun/scene/camera.h"
#include "tsun/scene/scene.h"
#include "tsun/view/view_buffers.h"

namespace tsun {

// The share of the ink kept at each pixel, in [0, 1] (1 everywhere without bands).
Grid<float> mist_factor(const std::vector<MistBand>& bands, const ViewBuffers& view,
                        const ViewCamera& camera);

void apply_mist(const std::vector<MistBand>& bands, const ViewBuffers& view,
                const ViewCamera& camera, Canvas& canvas);

}  // namespace tsun
