// The frame's Cryptomatte mattes (`output.cryptomatte`): per style, and per stroke, each name's
// share of the ink in the pixel after diffusion.
//
// A style's share is exact: its layer over ink.Y. A stroke's share is attributed: each style's
// ink in a pixel is split among that style's strokes by the carbon each laid, before diffusing,
// on the nearest papel where that style laid any (the pixel itself, where it did). Ink that
// diffused across the border between two strokes is so given to the nearer one; the figures
// are in docs/compositing.md and tests/unit/mattes_test.cpp.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsun/brush/stroke.h"
#include "tsun/core/grid.h"
#include "tsun/output/cryptomatte.h"
#include "tsun/paper/canvas.h"
#include "tsun/paper/diffusion.h"

namespace tsun {

// Which strokes laid the carbon at each papel, before it diffuses: up to kSlots strokes a papel
// with the carbon each laid (when more touch it, the ones that laid most, as far as the order
// of the deposits lets a fixed number of slots tell). Only the shares there are are kept, one
// list for the frame, a papel's together: most papels have none or one.
struct DepositShares {
  static constexpr int kSlots = 6;
  struct Share {
    uint32_t stroke;  // its index in the strokes painted
    float carbon;
  };
  int width = 0, height = 0;
  std::vector<Share> shares;
  // Per papel, where its shares start in `shares` and how many there are (0 to kSlots).
  std::unique_ptr<uint32_t[]> first;
  std::unique_ptr<uint8_t[]> count;
};

// From deposits painted with their sources (paint_strokes(..., sources = true)).
DepositShares deposit_shares(const TiledDeposits& deposits);

// The mattes of the types asked for ("style", "region", "stroke"), in that order. Styles are
// named by their layer, regions by `regions` (one a layer, "<layer>/region" where it is empty
// or missing; layers that share a name share its matte), strokes "<layer>/<id>".
// `ink` is the canvas's total (canvas.total_ink(), as the painting holds it).
std::vector<MatteImage> frame_mattes(const std::vector<std::string>& types, const Canvas& canvas,
                                     const Grid<float>& ink, const std::vector<Stroke>& strokes,
                                     const DepositShares* shares,
                                     const std::vector<std::string>& regions = {});

// A stroke's name in the matte: its layer and its id, which it keeps from frame to frame.
std::string stroke_matte_name(const std::string& layer, uint64_t id);

// Cryptomatte type names, by the scene's matte type.
std::string matte_type_name(const std::string& type);

}  // namespace tsun
