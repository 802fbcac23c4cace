#include "tsun/terrain/mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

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
