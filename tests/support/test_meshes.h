// Small analytic meshes for tests.
#pragma once
#include <cmath>

#include "tsun/core/random.h"
#include "tsun/terrain/mesh.h"

namespace tsun::testing {

// A UV sphere of the given radius at the origin, outward normals.
inline TriangleMesh sphere(float radius, int rings = 64, int segments = 128) {
  PolygonMesh m;
  m.positions.emplace_back(0, radius, 0);
  for (int r = 1; r < rings; ++r) {
    double phi = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      double th = 2 * M_PI * s / segments;
      m.positions.emplace_back(float(radius * std::sin(phi) * std::cos(th)),
                               float(radius * std::cos(phi)),
                               float(radius * std::sin(phi) * std::sin(th)));
    }
  }
  m.positions.emplace_back(0, -radius, 0);
  const int south = int(m.positions.size()) - 1;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  auto tri = [&](int a, int b, int c) {
    m.face_sizes.push_back(3);
    m.face_indices.insert(m.face_indices.end(), {a, b, c});
  };
  for (int s = 0; s < segments; ++s) tri(0, ring(1, s + 1), ring(1, s));
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      tri(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1));
      tri(ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  for (int s = 0; s < segments; ++s) tri(south, ring(rings - 1, s), ring(rings - 1, s + 1));
  return triangulate(m);
}

// A bumpy n x n height field (quads as pairs of triangles), heights from counter-based noise.
inline TriangleMesh bumpy_grid(int n, float cell, float amplitude, uint64_t seed) {
  PolygonMesh m;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      float h = amplitude * float(std::sin(c * 0.3) * std::cos(r * 0.25) +
                                  0.3 * random_uniform({seed, uint64_t(r), uint64_t(c)}));
      m.positions.emplace_back(c * cell, h, r * cell);
    }
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      m.face_sizes.push_back(4);
      m.face_indices.insert(m.face_indices.end(),
                            {r * n + c, (r + 1) * n + c, (r + 1) * n + c + 1, r * n + c + 1});
    }
  return triangulate(m);
}

// A height field y = height(x, z) on an n x n grid of the given cell size, centred on the origin.
template <typename Height>
TriangleMesh height_field(int n, float cell, Height&& height) {
  PolygonMesh m;
  const float half = 0.5f * cell * float(n - 1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const float x = c * cell - half, z = r * cell - half;
      m.positions.emplace_back(x, float(height(x, z)), z);
    }
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      m.face_sizes.push_back(4);
      m.face_indices.insert(m.face_indices.end(),
                            {r * n + c, (r + 1) * n + c, (r + 1) * n + c + 1, r * n + c + 1});
    }
  return triangulate(m);
}

}  // namespace tsun::testing
