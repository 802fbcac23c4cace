// Cameras from the files DCCs write: Nuke .chan, as Nuke and Blender's io_anim_nuke_chan write
// them (glTF cameras: gltf_file.h). A track holds one pose per frame it covers.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

struct CameraSample {
  int frame = 1;
  V3d position;                        // tsun's world: y up
  V3d forward{0, 0, -1}, up{0, 1, 0};  // unit
  double fov = 40;                     // vertical, degrees
};

struct CameraTrack {
  std::string file;
  std::vector<CameraSample> samples;  // by frame, no frame twice
  bool still = false;                 // one pose for every frame (a camera that does not move)
  const CameraSample* at(int frame) const;
};

struct ChanOptions {
  std::string rotation_order = "XYZ";  // Euler order as in Blender: XYZ turns about X first
  bool y_up = true;                    // false: the file is Z-up (Blender's world), turned here
  double fov = 40;                     // for files with no field of view column
};

// One line per frame: frame tx ty tz rx ry rz [vertical fov], rotations in degrees,
// whitespace-separated; '#' starts a comment. A line with another number of columns, or a
// value that is not a number, throws InputError naming the file, line and column.
CameraTrack read_chan_file(const std::string& path, const ChanOptions& options);

// The frames of `wanted` the track does not cover, as a short text ("50-52, 60"), or empty.
std::string missing_frames(const CameraTrack& track, const std::vector<int>& wanted);

}  // namespace tsun
