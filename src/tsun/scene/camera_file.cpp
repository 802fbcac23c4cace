#include "tsun/scene/camera_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "tsun/core/error.h"

namespace tsun {
namespace {

M33d rotation_about(int axis, double degrees) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  // Column-vector convention here: v' = R v.
  if (axis == 0) return M33d(1, 0, 0, 0, c, -s, 0, s, c);
  if (axis == 1) return M33d(c, 0, s, 0, 1, 0, -s, 0, c);
  return M33d(c, -s, 0, s, c, 0, 0, 0, 1);
}

// R v, for R written for column vectors (Imath multiplies row vectors: v R^T is R v).
V3d apply(const M33d& r, const V3d& v) {
  return v * r.transposed();
}

}  // namespace

const CameraSample* CameraTrack::at(int frame) const {
  if (still && !samples.empty()) return &samples.front();
  auto it = std::lower_bound(samples.begin(), samples.end(), frame,
                             [](const CameraSample& s, int f) { return s.frame < f; });
  return it != samples.end() && it->frame == frame ? &*it : nullptr;
}

CameraTrack read_chan_file(const std::string& path, const ChanOptions& o) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "cannot read the camera file");
  CameraTrack track;
  track.file = path;
  std::string line;
  int number = 0;
  std::set<int> seen;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = line.substr(0, line.find('#'));
    std::vector<std::pair<std::string, int>> columns;  // value, column
    for (size_t i = 0; i < text.size();) {
      if (std::isspace(static_cast<unsigned char>(text[i]))) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      columns.push_back({text.substr(i, j - i), int(i) + 1});
      i = j;
    }
    if (columns.empty()) continue;
    if (columns.size() != 7 && columns.size() != 8)
      throw InputError({path, number, 1},
                       fmt::format("line {} has {} columns; a .chan line is: frame tx ty tz rx ry "
                                   "rz [vertical fov]",
                                   number, columns.size()));
    double v[8];
    for (size_t c = 0; c < columns.size(); ++c) {
      std::istringstream s(columns[c].first);
      s >> v[c];
      if (!s || !s.eof() || !(std::fabs(v[c]) < 1e12))  // finite, and products stay finite
        throw InputError(
            {path, number, columns[c].second},
            fmt::format("'{}' is not a number (of magnitude below 1e12)", columns[c].first));
    }
    if (std::fabs(v[0]) > 1e9)  // int(1e300) is undefined behaviour
      throw InputError({path, number, columns[0].second},
                       fmt::format("frame {} is beyond frame 1e9", columns[0].first));
    if (v[0] != std::floor(v[0]))
      throw InputError({path, number, columns[0].second},
                       fmt::format("frame {} is not a whole number", columns[0].first));
    CameraSample s;
    s.frame = int(v[0]);
    if (!seen.insert(s.frame).second)
      throw InputError({path, number, columns[0].second},
                       fmt::format("frame {} is given twice", s.frame));
    s.fov = columns.size() == 8 ? v[7] : o.fov;
    if (!(s.fov > 0 && s.fov < 180))
      throw InputError({path, number, columns[7].second},
                       fmt::format("field of view {} is not between 0 and 180 degrees", s.fov));
    // Euler angles in the given order, the first letter turning first: R = R3 R2 R1.
    M33d r;  // identity
    for (char axis : o.rotation_order) {
      const int a = axis - 'X';
      r = rotation_about(a, v[1 + 3 + a]) * r;
    }
    V3d position(v[1], v[2], v[3]);
    V3d forward = apply(r, V3d(0, 0, -1)), up = apply(r, V3d(0, 1, 0));
    if (!o.y_up) {  // Z-up to Y-up: a quarter turn about X, as the exporter's own y_up does
      const M33d to_y = rotation_about(0, -90);
      position = apply(to_y, position), forward = apply(to_y, forward), up = apply(to_y, up);
    }
    s.position = position, s.forward = forward.normalized(), s.up = up.normalized();
    track.samples.push_back(s);
  }
  if (track.samples.empty()) throw InputError({path, 0, 0}, "the camera file has no frames");
  std::sort(track.samples.begin(), track.samples.end(),
            [](const CameraSample& a, const CameraSample& b) { return a.frame < b.frame; });
  return track;
}

std::string missing_frames(const CameraTrack& track, const std::vector<int>& wanted) {
  std::vector<int> missing;
  for (int f : std::set<int>(wanted.begin(), wanted.end()))
    if (!track.at(f)) missing.push_back(f);
  std::string out;
  for (size_t i = 0; i < missing.size();) {
    size_t j = i;
    while (j + 1 < missing.size() && missing[j + 1] == missing[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += j == i ? fmt::format("{}", missing[i]) : fmt::format("{}-{}", missing[i], missing[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace tsun
