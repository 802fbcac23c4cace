// A dense 2D array in row-major order, y down: the shape of every image-space buffer.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include <tbb/parallel_for.h>

#include "tsun/core/huge_pages.h"

namespace tsun {

template <typename T>
class Grid {
 public:
  Grid() = default;
  // Starts as zeros without writing them (ZeroPages: a large grid's pages are faulted in where
  // it is first used, in parallel); any other fill is written, a large grid's by every thread
  // (each faulting in its own fresh pages, which are slow to come on this kind of machine).
  Grid(int width, int height, const T& fill = T())
      : width_(width), height_(height), data_(static_cast<size_t>(width) * height) {
    static_assert(std::is_trivially_destructible_v<T>, "a grid holds plain values");
    const unsigned char zero[sizeof(T)] = {};
    if (std::memcmp(&fill, zero, sizeof(T)) == 0) return;
    constexpr size_t kChunk = (size_t(1) << 20) / sizeof(T);  // a MiB
    if (data_.size() <= kChunk) {
      std::fill(data_.begin(), data_.end(), fill);
      return;
    }
    T* p = data_.data();
    const size_t n = data_.size();
    tbb::parallel_for(size_t(0), (n + kChunk - 1) / kChunk, [&](size_t c) {
      std::fill(p + c * kChunk, p + std::min(n, (c + 1) * kChunk), fill);
    });
  }

  int width() const { return width_; }
  int height() const { return height_; }
  size_t size() const { return data_.size(); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  T& at(int x, int y) { return data_[static_cast<size_t>(y) * width_ + x]; }
  const T& at(int x, int y) const { return data_[static_cast<size_t>(y) * width_ + x]; }
  T* row(int y) { return data_.data() + static_cast<size_t>(y) * width_; }
  const T* row(int y) const { return data_.data() + static_cast<size_t>(y) * width_; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }

 private:
  int width_ = 0;
  int height_ = 0;
  ZeroPagesVector<T> data_;
};

}  // namespace tsun
