// Checks made on output paths before any work starts, so a bad path fails at once (exit 2)
// and nothing is half-written.
#pragma once
#include <string>
#include <vector>

#include "tsun/scene/scene.h"

namespace tsun {

// The folder of `path` must exist. `what` names the path in the error ("output").
void check_folder(const std::string& path, const char* what);

// `output` must not be one of `inputs` (the same file by any name: links and hard links are
// resolved). Throws InputError (exit 2) naming both.
void refuse_to_overwrite(const std::string& output, const std::vector<std::string>& inputs);

// Every file a scene reads: the scene, its terrain, its camera file, preset files and masks.
std::vector<std::string> scene_inputs(const Scene& scene);

// The outputs of a one-image command (tsun stroke, tsun drop): an EXR, and an optional
// preview and stats file, each in a folder that exists, none of them one of `inputs`.
void check_image_outputs(const std::string& exr, const std::string& preview,
                         const std::string& stats, const std::vector<std::string>& inputs);

}  // namespace tsun
