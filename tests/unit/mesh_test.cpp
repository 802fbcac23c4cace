#include "tsun/terrain/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include <map>
#include <random>
#include <utility>

#include "tsun/terrain/height_grid.h"

namespace tsun {
namespace {

// The edge list the slow, obvious way: every triangle side into a map keyed by its vertices.
std::vector<MeshEdge> edges_by_map(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> sides;
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      sides[{std::min(a, b), std::max(a, b)}].push_back(int(f));
    }
  std::vector<MeshEdge> edges;
  for (const auto& [key, faces] : sides) {
    if (faces.size() == 2)
      edges.push_back({key.first, key.second, faces[0], faces[1]});
    else
      for (int f : faces) edges.push_back({key.first, key.second, f, -1});
  }
  return edges;
}

TEST(Mesh, GridWithHolesMakesTheMeshOfOnePassInRowOrder) {
  // Rows are counted and written in parallel: the lists must be one row-order pass's, no-data
  // holes (here scattered over many rows, and a whole row) included.
  HeightGrid g;
  g.columns = 61, g.rows = 47;
  std::mt19937 random(5);
  for (int i = 0; i < g.columns * g.rows; ++i)
    g.heights.push_back(random() % 9 == 0 ? NAN : float(random() % 1000) / 10.0f);
  for (int c = 0; c < g.columns; ++c) g.heights[size_t(20 * g.columns + c)] = NAN;
  size_t missing = 0;
  const PolygonMesh m = grid_to_mesh(g, 7.5, &missing);
  std::vector<int> index(g.heights.size(), -1);
  std::vector<V3f> positions;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c)
      if (const float h = g.heights[size_t(r * g.columns + c)]; std::isfinite(h)) {
        index[size_t(r * g.columns + c)] = int(positions.size());
        positions.emplace_back(float(c * 7.5), h, float(r * 7.5));
      }
  std::vector<int> corners;
  for (int r = 0; r + 1 < g.rows; ++r)
    for (int c = 0; c + 1 < g.columns; ++c) {
      const int a = index[size_t(r * g.columns + c)], b = index[size_t((r + 1) * g.columns + c)];
      const int d = index[size_t((r + 1) * g.columns + c + 1)],
                e = index[size_t(r * g.columns + c + 1)];
      if (a >= 0 && b >= 0 && d >= 0 && e >= 0) corners.insert(corners.end(), {a, b, d, e});
    }
  EXPECT_EQ(missing, g.heights.size() - positions.size());
  EXPECT_EQ(m.positions, positions);
  EXPECT_EQ(m.face_indices, corners);
  EXPECT_EQ(m.face_sizes, std::vector<int>(corners.size() / 4, 4));
}

TEST(Mesh, TriangulateKeepsFaceOrderAndTheUsedVerticesInTheirOrder) {
  // Fans of triangles, quads and pentagons over 90000 faces, some with zero area (a repeated
  // corner, three in a line), and vertices no face uses: the result is one pass's, in face
  // order, with the used vertices in their order (numbered by blocks of 65536 in parallel:
  // three blocks here), and the normals and bounds as one pass works them out.
  std::mt19937 random(11);
  PolygonMesh p;
  for (int i = 0; i < 150000; ++i)
    p.positions.emplace_back(float(random() % 997), float(random() % 89), float(random() % 991));
  p.positions.emplace_back(0.f, 0.f, 0.f), p.positions.emplace_back(1.f, 0.f, 0.f);
  p.positions.emplace_back(2.f, 0.f, 0.f);  // three in a line: 150000..150002
  std::vector<std::array<int, 3>> expected;
  size_t degenerate = 0;
  for (int f = 0; f < 90000; ++f) {
    const int n = 3 + int(random() % 3);
    std::vector<int> c;
    for (int k = 0; k < n; ++k) c.push_back(int(random() % 140000));  // 140000.. unused
    if (f % 97 == 0) c[1] = c[0];
    if (f % 389 == 0) c = {150000, 150001, 150002};
    p.face_sizes.push_back(int(c.size()));
    p.face_indices.insert(p.face_indices.end(), c.begin(), c.end());
    for (size_t k = 1; k + 1 < c.size(); ++k) {
      const V3f& a = p.positions[size_t(c[0])];
      const V3f cross = (p.positions[size_t(c[k])] - a).cross(p.positions[size_t(c[k + 1])] - a);
      if (cross.length2() > 0 && c[0] != c[k] && c[k] != c[k + 1] && c[0] != c[k + 1])
        expected.push_back({c[0], c[k], c[k + 1]});
      else
        ++degenerate;
    }
  }
  std::vector<int> kept(p.positions.size(), -1);
  std::vector<V3f> positions;
  for (const auto& t : expected)
    for (int v : t) kept[size_t(v)] = 0;
  for (size_t v = 0; v < kept.size(); ++v)
    if (kept[v] == 0) kept[v] = int(positions.size()), positions.push_back(p.positions[v]);
  MeshReport report;
  const TriangleMesh m = triangulate(p, &report);
  ASSERT_EQ(m.triangles.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(m.triangles[i][k], kept[size_t(expected[i][k])]) << i;
  EXPECT_EQ(m.positions, positions);
  EXPECT_EQ(report.degenerate_faces_removed, degenerate);
  EXPECT_EQ(report.unused_vertices_removed, p.positions.size() - positions.size());
  Box3f box;
  for (const V3f& v : positions) box.extendBy(v);
  EXPECT_EQ(m.bounds.min, box.min);
  EXPECT_EQ(m.bounds.max, box.max);
  std::vector<V3d> sum(positions.size(), V3d(0, 0, 0));
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& t = m.triangles[i];
    const V3f c = (positions[size_t(t[1])] - positions[size_t(t[0])])
                      .cross(positions[size_t(t[2])] - positions[size_t(t[0])]);
    ASSERT_EQ(m.face_normals[i], c.normalized()) << i;
    const V3d cd = to_d(positions[size_t(t[1])] - positions[size_t(t[0])])
                       .cross(to_d(positions[size_t(t[2])] - positions[size_t(t[0])]));
    for (int v : t) sum[size_t(v)] += cd;
  }
  ASSERT_EQ(m.vertex_normals.size(), positions.size());
  for (size_t v = 0; v < sum.size(); ++v) {
    const V3d n = sum[v].length2() > 0 ? sum[v].normalized() : V3d(0, 1, 0);
    ASSERT_EQ(m.vertex_normals[v], V3f(float(n.x), float(n.y), float(n.z))) << v;
  }
  EXPECT_GT(degenerate, 900u);
}

TEST(Mesh, EdgesPairTheFacesBesideThemAsAMapWould) {
  // A 50x50 grid of vertices split into triangles in a shuffled order, plus a fin (a third
  // face on one interior edge: non-manifold) and a lone triangle (three borders). 2500
  // vertices: build_edges writes the edges of each 1024 in parallel, so three blocks.
  const int n = 50;
  TriangleMesh mesh;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) mesh.positions.emplace_back(float(c), 0.f, float(r));
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const int a = r * n + c, b = a + 1, d = a + n, e = d + 1;
      mesh.triangles.push_back({a, d, e});
      mesh.triangles.push_back({a, e, b});
    }
  std::mt19937 random(7);
  std::shuffle(mesh.triangles.begin(), mesh.triangles.end(), random);
  mesh.positions.emplace_back(0.5f, 1.f, 0.5f);
  mesh.triangles.push_back({0, n + 1, n * n});
  mesh.positions.emplace_back(5.f, 5.f, 5.f);
  mesh.positions.emplace_back(6.f, 5.f, 5.f);
  mesh.positions.emplace_back(5.f, 6.f, 5.f);
  mesh.triangles.push_back({n * n + 1, n * n + 2, n * n + 3});

  const MeshEdges edges = build_edges(mesh);
  const std::vector<MeshEdge> expected = edges_by_map(mesh);
  ASSERT_EQ(edges.size(), expected.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(edges[i].v0, expected[i].v0) << i;
    EXPECT_EQ(edges[i].v1, expected[i].v1) << i;
    EXPECT_EQ(edges[i].f0, expected[i].f0) << i;
    EXPECT_EQ(edges[i].f1, expected[i].f1) << i;
  }
  // The grid's own count: 3(n-1)^2 + 2(n-1) edges; the fin adds two border sides and turns
  // one shared edge into three borders (+2 entries); the lone triangle adds three.
  const size_t grid_edges = 3 * (n - 1) * (n - 1) + 2 * (n - 1);
  EXPECT_EQ(edges.size(), grid_edges + 2 + 2 + 3);
}

}  // namespace
}  // namespace tsun
