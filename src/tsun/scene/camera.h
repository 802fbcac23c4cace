// The camera of a frame: keys interpolated smoothly in time, or a default framing of the
// terrain; and the projection the view buffers and outlines share.
#pragma once
#include <vector>

#include "tsun/core/math.h"
#include "tsun/scene/scene.h"

namespace tsun {

struct TriangleMesh;

struct CameraPose {
  V3d position;
  V3d look_at;
  double fov = 40;  // vertical, degrees
  V3d up{0, 1, 0};  // the picture's up, as near as it can be to perpendicular to the view
};

// Cubic Hermite interpolation through the keys with tangents from the neighbouring keys
// (Catmull-Rom, spaced by frame): position, look_at and fov are continuous and so is their
// velocity. Before the first key and after the last the camera holds still.
CameraPose interpolate_camera(const std::vector<CameraKey>& keys, double frame);

// The framing of a terrain no scene gives a camera for, composed as a landscape painter would
// ("high distance"): the eye a little above the ground inside the terrain, looking level or
// slightly up at the highest summit, which sits 30% from the top of the frame; the mountains
// fill the frame and the sky is a strip above them. A search over the side the eye stands on
// (the south, from +Z towards -Z, preferred), its distance and height, the field of view and
// where across the frame the summit sits, scored on a coarse top-down copy of the terrain
// rasterised at a few thousand pixels: coverage, no sky below the horizon (which would show the
// terrain's bare edge), the summit in sight. Deterministic, and fast for any mesh size.
CameraPose default_camera(const TriangleMesh& mesh, double aspect);

// A perspective pinhole camera. Camera space: X right, Y up, looking down -Z.
// Pixels: x right, y down, pixel (i, j) covers [i, i+1) x [j, j+1).
class ViewCamera {
 public:
  ViewCamera(const CameraPose& pose, int width, int height, double near_clip);

  const V3d& position() const { return position_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double near_clip() const { return near_; }
  const M44d& camera_from_world() const { return camera_from_world_; }
  // Projection to normalised device coordinates [-1, 1]^2 (x right, y up), OpenGL-style depth.
  const M44d& ndc_from_camera() const { return ndc_from_camera_; }

  V3d to_camera(const V3d& world) const { return world * camera_from_world_; }
  // Pixel position of a camera-space point in front of the camera (z < 0).
  V2d camera_to_pixel(const V3d& c) const {
    return V2d(width_ * 0.5 * (1 + c.x / (-c.z * tan_x_)),
               height_ * 0.5 * (1 - c.y / (-c.z * tan_y_)));
  }
  // tan of half the vertical field of view: a length L at distance d spans
  // L / (2 d tan) of the image's height.
  double tan_half_fov_y() const { return tan_y_; }
  // World-space direction of the ray through a pixel position (unit length). Inline: the view
  // asks it of every pixel twice (trace_view and shade_view).
  V3d ray_direction(double px, double py) const {
    const V3d c((2 * px / width_ - 1) * tan_x_, (1 - 2 * py / height_) * tan_y_, -1);
    V3d w;
    world_from_camera_.multDirMatrix(c, w);
    return w.normalized();
  }

 private:
  V3d position_;
  int width_, height_;
  double near_;
  double tan_x_, tan_y_;
  M44d camera_from_world_;
  M44d world_from_camera_;
  M44d ndc_from_camera_;
};

}  // namespace tsun
