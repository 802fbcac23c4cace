#include "tsun/scene/camera.h"

#include <algorithm>
#include <cmath>

namespace tsun {
namespace {

struct Sample {
  V3d position, look_at;
  double fov;
};

Sample sample_of(const CameraKey& k) {
  return {k.position, k.look_at, k.fov};
}

template <typename T>
T hermite(const T& p0, const T& p1, const T& m0, const T& m1, double t, double h) {
  double t2 = t * t, t3 = t2 * t;
  return p0 * (2 * t3 - 3 * t2 + 1) + m0 * (h * (t3 - 2 * t2 + t)) + p1 * (-2 * t3 + 3 * t2) +
         m1 * (h * (t3 - t2));
}

}  // namespace

CameraPose interpolate_camera(const std::vector<CameraKey>& unsorted, double frame) {
  std::vector<CameraKey> keys = unsorted;
  std::sort(keys.begin(), keys.end(),
            [](const auto& a, const auto& b) { return a.frame < b.frame; });
  if (frame <= keys.front().frame)
    return {keys.front().position, keys.front().look_at, keys.front().fov};
  if (frame >= keys.back().frame)
    return {keys.back().position, keys.back().look_at, keys.back().fov};
  size_t i = 0;
  while (keys[i + 1].frame < frame) ++i;
  const size_t n = keys.size();
  // Tangent at key k, in units per frame: a centred difference, one-sided at the ends.
  auto tangent = [&](size_t k) {
    size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    double df = keys[b].frame - keys[a].frame;
    Sample sa = sample_of(keys[a]), sb = sample_of(keys[b]);
    return Sample{(sb.position - sa.position) / df, (sb.look_at - sa.look_at) / df,
                  (sb.fov - sa.fov) / df};
  };
  Sample p0 = sample_of(keys[i]), p1 = sample_of(keys[i + 1]);
  Sample m0 = tangent(i), m1 = tangent(i + 1);
  double h = keys[i + 1].frame - keys[i].frame;
  double t = (frame - keys[i].frame) / h;
  CameraPose pose;
  pose.position = hermite(p0.position, p1.position, m0.position, m1.position, t, h);
  pose.look_at = hermite(p0.look_at, p1.look_at, m0.look_at, m1.look_at, t, h);
  pose.fov = std::clamp(hermite(p0.fov, p1.fov, m0.fov, m1.fov, t, h), 0.1, 179.0);
  return pose;
}

CameraPose default_camera(const Box3f& bounds, double aspect, double fov) {
  V3d lo = to_d(bounds.min), hi = to_d(bounds.max);
  V3d centre = (lo + hi) * 0.5;
  double radius = std::max((hi - lo).length() * 0.5, 1e-6);
  const double elevation = 30 * M_PI / 180, azimuth = 30 * M_PI / 180;
  V3d dir(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
          std::cos(azimuth) * std::cos(elevation));  // from the centre towards the camera
  // The nearest distance at which all eight corners of the box land inside 90% of the frame.
  const double tan_v = std::tan(fov * M_PI / 360), tan_h = tan_v * aspect;
  auto fits = [&](double distance) {
    V3d eye = centre + dir * distance;
    V3d forward = (centre - eye).normalized();
    V3d right = forward.cross(V3d(0, 1, 0)).normalized();
    V3d up = right.cross(forward);
    for (int i = 0; i < 8; ++i) {
      V3d corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
      V3d v = corner - eye;
      double z = v.dot(forward);
      if (z <= 0 || std::abs(v.dot(right)) > 0.9 * z * tan_h ||
          std::abs(v.dot(up)) > 0.9 * z * tan_v)
        return false;
    }
    return true;
  };
  double near = 0, far = radius * 2;
  while (!fits(far)) far *= 2;
  for (int i = 0; i < 50; ++i) (fits((near + far) / 2) ? far : near) = (near + far) / 2;
  return {centre + dir * far, centre, fov};
}

ViewCamera::ViewCamera(const CameraPose& pose, int width, int height, double near_clip)
    : position_(pose.position), width_(width), height_(height), near_(near_clip) {
  tan_y_ = std::tan(pose.fov * M_PI / 360);
  tan_x_ = tan_y_ * double(width) / height;
  V3d forward = (pose.look_at - pose.position).normalized();
  V3d up = pose.up.length() > 0 ? pose.up.normalized() : V3d(0, 1, 0);
  // Looking straight along up: take north (-Z) as the picture's up.
  if (std::abs(forward.dot(up)) > 0.9999) up = V3d(0, 0, -1);
  V3d right = forward.cross(up).normalized();
  V3d true_up = right.cross(forward);
  // Imath multiplies row vectors: p_world = p_camera * world_from_camera.
  world_from_camera_ =
      M44d(right.x, right.y, right.z, 0, true_up.x, true_up.y, true_up.z, 0, -forward.x, -forward.y,
           -forward.z, 0, position_.x, position_.y, position_.z, 1);
  camera_from_world_ = world_from_camera_.inverse();
  const double f = 1e7 * near_;  // a far plane for the matrix only; nothing is clipped by it
  ndc_from_camera_ = M44d(1 / tan_x_, 0, 0, 0, 0, 1 / tan_y_, 0, 0, 0, 0,
                          -(f + near_) / (f - near_), -1, 0, 0, -2 * f * near_ / (f - near_), 0);
}

V3d ViewCamera::ray_direction(double px, double py) const {
  V3d c((2 * px / width_ - 1) * tan_x_, (1 - 2 * py / height_) * tan_y_, -1);
  V3d w;
  world_from_camera_.multDirMatrix(c, w);
  return w.normalized();
}

}  // namespace tsun
