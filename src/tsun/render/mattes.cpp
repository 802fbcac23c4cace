#include "tsun/render/mattes.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <map>

#include "tsun/brush/hairy_brush.h"  // PixelBox

namespace tsun {

namespace {

constexpr uint32_t kNoSource = ~0u;

// Per papel, the nearest papel (chamfer distance, 3 straight and 4 diagonal) for which
// `is_source` holds, or kNoSource; two raster passes, so exact enough for a
// nearest-deposit rule and the same on every run.
template <typename IsSource>
std::vector<uint32_t> nearest_source(int W, int H, IsSource&& is_source) {
  const size_t n = size_t(W) * H;
  // Farther than any path, and far from overflowing when a step is added: a papel with no
  // source yet never wins, without a test of its own.
  constexpr uint32_t kFar = 1u << 30;
  std::vector<uint32_t> source(n, kNoSource);
  std::vector<uint32_t> dist(n, kFar);
  for (size_t i = 0; i < n; ++i)
    if (is_source(i)) source[i] = uint32_t(i), dist[i] = 0;
  auto relax = [&](size_t i, size_t j, uint32_t step) {
    if (dist[j] + step < dist[i]) dist[i] = dist[j] + step, source[i] = source[j];
  };
  // Forward: from the left, the upper left, above and the upper right.
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      if (x > 0) relax(i, i - 1, 3);
      if (y > 0) {
        const size_t up = i - size_t(W);
        relax(i, up, 3);
        if (x > 0) relax(i, up - 1, 4);
        if (x + 1 < W) relax(i, up + 1, 4);
      }
    }
  // Backward: from the right, the lower right, below and the lower left.
  for (int y = H - 1; y >= 0; --y)
    for (int x = W - 1; x >= 0; --x) {
      const size_t i = size_t(y) * W + x;
      if (x + 1 < W) relax(i, i + 1, 3);
      if (y + 1 < H) {
        const size_t down = i + size_t(W);
        relax(i, down, 3);
        if (x + 1 < W) relax(i, down + 1, 4);
        if (x > 0) relax(i, down - 1, 4);
      }
    }
  return source;
}

}  // namespace

DepositShares deposit_shares(const TiledDeposits& deposits) {
  constexpr int K = DepositShares::kSlots, T = TiledDeposits::kTile;
  using Share = DepositShares::Share;
  DepositShares out;
  out.width = deposits.width, out.height = deposits.height;
  const size_t n = size_t(out.width) * out.height;
  out.first.reset(new uint32_t[n]);  // each papel's set below, by the tile it lies in
  out.count.reset(new uint8_t[n]);
  // A tile's deposits land on its own papels only: the tiles in parallel, each into slots of
  // its own (K a papel), then its papels' filled slots in order into the tile's list.
  std::vector<std::vector<Share>> tile_shares(deposits.tiles.size());
  auto tile_box = [&](size_t t) {  // the papels of tile t
    const int x0 = int(t % size_t(deposits.tiles_x)) * T,
              y0 = int(t / size_t(deposits.tiles_x)) * T;
    return PixelBox{x0, y0, std::min(out.width, x0 + T), std::min(out.height, y0 + T)};
  };
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, deposits.tiles.size()),
      [&](const tbb::blocked_range<size_t>& range) {
        std::vector<Share> slots(size_t(T) * T * K);
        std::vector<uint8_t> used(size_t(T) * T);
        for (size_t t = range.begin(); t != range.end(); ++t) {
          const PixelBox box = tile_box(t);
          const int x0 = box.x0, y0 = box.y0;
          std::fill(used.begin(), used.end(), uint8_t(0));
          const std::vector<InkDeposit>& tile = deposits.tiles[t];
          const std::vector<TiledDeposits::SourceRun>& runs = deposits.sources.at(t);
          size_t run = 0;
          for (size_t i = 0; i < tile.size(); ++i) {
            while (run + 1 < runs.size() && runs[run + 1].first <= i) ++run;
            const InkDeposit& d = tile[i];
            const float c = d.fine + d.coarse;
            if (!(c > 0)) continue;
            const uint32_t from = runs[run].stroke;
            const size_t local = size_t(int(d.papel / uint32_t(out.width)) - y0) * T +
                                 size_t(int(d.papel % uint32_t(out.width)) - x0);
            Share* s = &slots[local * K];
            uint8_t& filled = used[local];
            int slot = 0, smallest = 0;
            while (slot < filled && s[slot].stroke != from) {
              if (s[slot].carbon < s[smallest].carbon) smallest = slot;
              ++slot;
            }
            if (slot < filled) {
              s[slot].carbon += c;
            } else if (filled < K) {
              s[filled++] = {from, c};
            } else if (c > s[smallest].carbon) {  // all slots taken by others: the least gives way
              s[smallest] = {from, c};
            }
          }
          std::vector<Share>& list = tile_shares[t];
          for (int y = y0; y < box.y1; ++y)
            for (int x = x0; x < box.x1; ++x) {
              const size_t local = size_t(y - y0) * T + size_t(x - x0);
              const size_t papel = size_t(y) * out.width + size_t(x);
              out.first[papel] = uint32_t(list.size());  // within the tile, until moved below
              out.count[papel] = used[local];
              list.insert(list.end(), &slots[local * K], &slots[local * K] + used[local]);
            }
        }
      });
  // One list, the tiles' one after another.
  std::vector<size_t> start(tile_shares.size() + 1, 0);
  for (size_t t = 0; t < tile_shares.size(); ++t) start[t + 1] = start[t] + tile_shares[t].size();
  out.shares.resize(start.back());
  tbb::parallel_for(size_t(0), tile_shares.size(), [&](size_t t) {
    std::copy(tile_shares[t].begin(), tile_shares[t].end(),
              out.shares.begin() + ptrdiff_t(start[t]));
    const PixelBox box = tile_box(t);
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x)
        out.first[size_t(y) * out.width + size_t(x)] += uint32_t(start[t]);
  });
  return out;
}

std::string stroke_matte_name(const std::string& layer, uint64_t id) {
  return fmt::format("{}/{}", layer, id);
}

std::string matte_type_name(const std::string& type) {
  if (type == "style") return "CryptoStyle";
  if (type == "region") return "CryptoRegion";
  return "CryptoStroke";
}

std::vector<MatteImage> frame_mattes(const std::vector<std::string>& types, const Canvas& canvas,
                                     const Grid<float>& ink, const std::vector<Stroke>& strokes,
                                     const DepositShares* shares,
                                     const std::vector<std::string>& regions) {
  const int W = canvas.width(), H = canvas.height();
  const int L = int(canvas.layer_names().size());
  std::vector<MatteImage> out;
  for (const std::string& type : types) {
    if (type == "style") {
      MatteImage m(matte_type_name(type), canvas.layer_names(), W, H);
      tbb::parallel_for(0, H, [&](int y) {
        m.set_row(y, [&](int x, MatteImage::Coverage& c) {
          const float total = ink.at(x, y);
          if (total > 0)
            for (int l = 0; l < L; ++l)
              if (const float v = canvas.layer(l).at(x, y); v > 0)
                c.emplace_back(uint32_t(l), v / total);
        });
      });
      out.push_back(std::move(m));
    } else if (type == "region") {
      // Each layer's region, by name: layers of one region add up.
      std::vector<std::string> names;
      std::vector<uint32_t> region_of(static_cast<size_t>(L));
      for (int l = 0; l < L; ++l) {
        const std::string name = size_t(l) < regions.size() && !regions[size_t(l)].empty()
                                     ? regions[size_t(l)]
                                     : canvas.layer_names()[size_t(l)] + "/region";
        auto at = std::find(names.begin(), names.end(), name);
        region_of[size_t(l)] = uint32_t(at - names.begin());
        if (at == names.end()) names.push_back(name);
      }
      MatteImage m(matte_type_name(type), names, W, H);
      tbb::parallel_for(0, H, [&](int y) {
        std::vector<float> sum(names.size());
        m.set_row(y, [&](int x, MatteImage::Coverage& c) {
          const float total = ink.at(x, y);
          if (!(total > 0)) return;
          std::fill(sum.begin(), sum.end(), 0.0f);
          for (int l = 0; l < L; ++l) sum[region_of[size_t(l)]] += canvas.layer(l).at(x, y);
          for (size_t r = 0; r < names.size(); ++r)
            if (sum[r] > 0) c.emplace_back(uint32_t(r), sum[r] / total);
        });
      });
      out.push_back(std::move(m));
    } else if (type == "stroke" && shares) {
      // Names: one a stroke, "<layer>/<id>"; two strokes of one name share it.
      std::vector<std::string> names;
      std::map<std::string, uint32_t> index;
      std::vector<uint32_t> name_of(strokes.size());
      for (size_t s = 0; s < strokes.size(); ++s) {
        const std::string name =
            stroke_matte_name(canvas.layer_names().at(size_t(strokes[s].layer)), strokes[s].id);
        auto [it, added] = index.emplace(name, uint32_t(names.size()));
        if (added) names.push_back(name);
        name_of[s] = it->second;
      }
      // Each share's layer (int16: a canvas of 32768 layers would be 256 GB at 1080p). The
      // per-pixel loops below read it for every share, and a Stroke is too large to look up
      // there.
      const std::vector<DepositShares::Share>& all = shares->shares;
      std::vector<int16_t> share_layer(all.size());
      tbb::parallel_for(size_t(0), all.size(),
                        [&](size_t i) { share_layer[i] = int16_t(strokes[all[i].stroke].layer); });
      // Per layer, the nearest papel where that layer's strokes laid carbon.
      std::vector<std::vector<uint32_t>> source(static_cast<size_t>(L));
      tbb::parallel_for(0, L, [&](int l) {
        source[size_t(l)] = nearest_source(W, H, [&](size_t p) {
          const size_t first = shares->first[p], end = first + shares->count[p];
          for (size_t k = first; k < end; ++k)
            if (share_layer[k] == l) return true;
          return false;
        });
      });
      MatteImage m(matte_type_name(type), names, W, H);
      tbb::parallel_for(0, H, [&](int y) {
        m.set_row(y, [&](int x, MatteImage::Coverage& c) {
          const size_t p = size_t(y) * W + x;
          const float total = ink.at(x, y);
          if (!(total > 0)) return;
          for (int l = 0; l < L; ++l) {
            const float v = canvas.layer(l).at(x, y);
            if (!(v > 0)) continue;
            const uint32_t q = source[size_t(l)][p];
            if (q == kNoSource) continue;
            const size_t first = shares->first[q], end = first + shares->count[q];
            double sum = 0;
            for (size_t k = first; k < end; ++k)
              if (share_layer[k] == l) sum += all[k].carbon;
            for (size_t k = first; k < end; ++k) {
              if (share_layer[k] != l) continue;
              const uint32_t name = name_of[all[k].stroke];
              const float share = float(double(v / total) * double(all[k].carbon) / sum);
              auto same =
                  std::find_if(c.begin(), c.end(), [&](const auto& e) { return e.first == name; });
              if (same != c.end())
                same->second += share;
              else
                c.emplace_back(name, share);
            }
          }
        });
      });
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace tsun
