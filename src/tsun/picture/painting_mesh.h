// The painting mesh of one region (thesis 6.1, Figs 6.3 and 6.4): 10 x 10 cells wrapping the
// rock's contour, which orient and place the texture strokes. Column u runs from the left side
// (V_LU-V_LD) to the right, row v from the top side (V_LU-V_RU) down.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "tsun/core/math.h"
#include "tsun/picture/contour.h"

namespace tsun {

struct Corners {
  V2d lu, ld, ru, rd;  // the four points the user gives, near the rock's corners
};

class PaintingMesh {
 public:
  static constexpr int kCells = 10;
  static constexpr int kSide = kCells + 1;

  // Builds the mesh or says why it cannot (a diagonal misses the contour, the corners are out
  // of order around it).
  static std::optional<PaintingMesh> make(const Contour& contour, const Corners& user,
                                          std::string& why);

  const V2d& vertex(int column, int row) const { return vertex_[size_t(row) * kSide + column]; }
  // u, v in [0, 1]: linear over the two triangles of each cell (split along whichever diagonal
  // keeps both turning the mesh's way).
  V2d at(double u, double v) const;
  // The (u, v) of a picture point inside the mesh.
  std::optional<V2d> uv_of(const V2d& p) const;
  // The first cell that neither diagonal splits into two triangles turning the mesh's way (it
  // is folded over or twisted), as column, row.
  std::optional<std::pair<int, int>> folded_cell() const;
  // The four corners on the contour (step 1).
  Corners corners() const;

 private:
  void choose_diagonals();
  std::array<V2d, size_t(kSide) * kSide> vertex_;
  // Per cell: 0 splits along a-c (top-left to bottom-right), 1 along b-d, 2 neither.
  std::array<uint8_t, size_t(kCells) * kCells> split_{};
};

}  // namespace tsun
