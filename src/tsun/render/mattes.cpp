#include "tsun/render/mattes.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <map>

namespace tsun {

namespace {

// Per papel, the nearest papel (chamfer distance, 3 straight and 4 diagonal) for which
// `is_source` holds, or DepositShares::kNone; two raster passes, so exact enough for a
// nearest-deposit rule and the same on every run.
template <typename IsSource>
std::vector<uint32_t> nearest_source(int W, int H, IsSource&& is_source) {
  const size_t n = size_t(W) * H;
  // Farther than any path, and far from overflowing when a step is added: a papel with no
  // source yet never wins, without a test of its own.
  constexpr uint32_t kFar = 1u << 30;
  std::vector<uint32_t> source(n, DepositShares::kNone);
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
  constexpr int K = DepositShares::kSlots;
  DepositShares out;
  out.width = deposits.width, out.height = deposits.height;
  const size_t n = size_t(out.width) * out.height;
  out.stroke.reset(new uint32_t[n * K]);
  out.carbon.reset(new float[n * K]);
  // A tile's deposits land on its own papels only: the tiles in parallel, each first emptying
  // its papels' slots.
  constexpr int T = TiledDeposits::kTile;
  tbb::parallel_for(size_t(0), deposits.tiles.size(), [&](size_t t) {
    const int x0 = int(t % size_t(deposits.tiles_x)) * T,
              y0 = int(t / size_t(deposits.tiles_x)) * T;
    const int x1 = std::min(out.width, x0 + T), y1 = std::min(out.height, y0 + T);
    for (int y = y0; y < y1; ++y) {
      const size_t first = (size_t(y) * out.width + size_t(x0)) * K, count = size_t(x1 - x0) * K;
      std::fill_n(&out.stroke[first], count, DepositShares::kNone);
      std::fill_n(&out.carbon[first], count, 0.0f);
    }
    const std::vector<InkDeposit>& tile = deposits.tiles[t];
    const std::vector<uint32_t>& from = deposits.sources.at(t);
    for (size_t i = 0; i < tile.size(); ++i) {
      const InkDeposit& d = tile[i];
      const float c = d.fine + d.coarse;
      if (!(c > 0)) continue;
      uint32_t* s = &out.stroke[size_t(d.papel) * K];
      float* a = &out.carbon[size_t(d.papel) * K];
      int slot = 0, smallest = 0;
      while (slot < K && s[slot] != from[i] && s[slot] != DepositShares::kNone) {
        if (a[slot] < a[smallest]) smallest = slot;
        ++slot;
      }
      if (slot < K) {
        s[slot] = from[i];
        a[slot] += c;
      } else if (c > a[smallest]) {  // all slots taken by others: the least of them gives way
        s[smallest] = from[i];
        a[smallest] = c;
      }
    }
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
        std::vector<std::pair<uint32_t, float>> c;
        for (int x = 0; x < W; ++x) {
          c.clear();
          const float total = ink.at(x, y);
          if (total > 0)
            for (int l = 0; l < L; ++l)
              if (const float v = canvas.layer(l).at(x, y); v > 0)
                c.emplace_back(uint32_t(l), v / total);
          m.set(x, y, c);
        }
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
        std::vector<std::pair<uint32_t, float>> c;
        std::vector<float> sum(names.size());
        for (int x = 0; x < W; ++x) {
          c.clear();
          std::fill(sum.begin(), sum.end(), 0.0f);
          const float total = ink.at(x, y);
          if (total > 0) {
            for (int l = 0; l < L; ++l) sum[region_of[size_t(l)]] += canvas.layer(l).at(x, y);
            for (size_t r = 0; r < names.size(); ++r)
              if (sum[r] > 0) c.emplace_back(uint32_t(r), sum[r] / total);
          }
          m.set(x, y, c);
        }
      });
      out.push_back(std::move(m));
    } else if (type == "stroke" && shares) {
      constexpr int K = DepositShares::kSlots;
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
      // Each slot's layer, or -1 (int16: a canvas of 32768 layers would be 256 GB at 1080p).
      // The per-pixel loops below read it for every slot, and a Stroke is too large to look up
      // there.
      std::vector<int> layer_of(strokes.size());
      for (size_t s = 0; s < strokes.size(); ++s) layer_of[s] = strokes[s].layer;
      const size_t slots = size_t(W) * H * K;
      std::unique_ptr<int16_t[]> slot_layer(new int16_t[slots]);  // every one set just below
      tbb::parallel_for(size_t(0), slots, [&](size_t i) {
        const uint32_t s = shares->stroke[i];
        slot_layer[i] = s == DepositShares::kNone ? int16_t(-1) : int16_t(layer_of[s]);
      });
      // Per layer, the nearest papel where that layer's strokes laid carbon.
      std::vector<std::vector<uint32_t>> source(static_cast<size_t>(L));
      tbb::parallel_for(0, L, [&](int l) {
        source[size_t(l)] = nearest_source(W, H, [&](size_t p) {
          for (int k = 0; k < K; ++k)
            if (slot_layer[p * K + k] == l) return true;
          return false;
        });
      });
      MatteImage m(matte_type_name(type), names, W, H);
      tbb::parallel_for(0, H, [&](int y) {
        std::vector<std::pair<uint32_t, float>> c;
        for (int x = 0; x < W; ++x) {
          c.clear();
          const size_t p = size_t(y) * W + x;
          const float total = ink.at(x, y);
          if (total > 0)
            for (int l = 0; l < L; ++l) {
              const float v = canvas.layer(l).at(x, y);
              const uint32_t q = source[size_t(l)][p];
              if (!(v > 0) || q == DepositShares::kNone) continue;
              const int16_t* at = &slot_layer[size_t(q) * K];
              double sum = 0;
              for (int k = 0; k < K; ++k)
                if (at[k] == l) sum += shares->carbon[size_t(q) * K + k];
              for (int k = 0; k < K; ++k) {
                if (at[k] != l) continue;
                const uint32_t s = shares->stroke[size_t(q) * K + k];
                const float share =
                    float(double(v / total) * double(shares->carbon[size_t(q) * K + k]) / sum);
                auto same = std::find_if(c.begin(), c.end(),
                                         [&](const auto& e) { return e.first == name_of[s]; });
                if (same != c.end())
                  same->second += share;
                else
                  c.emplace_back(name_of[s], share);
              }
            }
          m.set(x, y, c);
        }
      });
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace tsun
