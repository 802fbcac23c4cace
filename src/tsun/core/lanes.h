// Four floats at once in GCC's portable vector extension (SSE on x86-64, NEON on arm64), for
// the inner loops the compiler will not vectorise by itself. Each lane does exactly what the
// scalar code would, so results do not depend on whether a loop runs in lanes or not.
#pragma once
#include <cstdint>
#include <cstring>

// A hot loop's function built twice, for AVX2 and for the baseline, the CPU choosing at load
// time (GCC's function multi-versioning, x86-64 only). AVX2 alone, not FMA: each element gets
// the same IEEE operations in the same order, so the pixels do not depend on the machine.
// What such a function calls must be inlined into it to share its version (TSUN_INLINE).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TSUN_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define TSUN_AVX2_CLONES
#endif
#define TSUN_INLINE inline __attribute__((always_inline))
// The same for a lambda, written after its parameters: `[&](int i) TSUN_INLINE_LAMBDA { ... }`.
// (GCC does not inline a lambda called in a hot loop by itself when the loop is large.)
#define TSUN_INLINE_LAMBDA __attribute__((always_inline))

namespace tsun::lanes {

constexpr int kWidth = 4;
using f4 = float __attribute__((vector_size(16)));
using i4 = int32_t __attribute__((vector_size(16)));  // masks: -1 true, 0 false

inline f4 load(const float* p) {
  f4 out;
  std::memcpy(&out, p, sizeof out);
  return out;
}
inline void store(float* p, f4 v) {
  std::memcpy(p, &v, sizeof v);
}
inline f4 splat(float v) {
  return f4{} + v;
}
// std::max(a, b) and std::min(a, b), lane by lane.
inline f4 vmax(f4 a, f4 b) {
  return a < b ? b : a;
}
inline f4 vmin(f4 a, f4 b) {
  return b < a ? b : a;
}
inline f4 vabs(f4 a) {
  return a < 0 ? -a : a;
}
inline f4 clamp01(f4 a) {
  return vmin(vmax(a, splat(0)), splat(1));
}
inline f4 select(i4 mask, f4 a, f4 b) {
  return mask ? a : b;
}
inline bool any(i4 mask) {
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
}
inline i4 lane_index(int first) {
  return i4{0, 1, 2, 3} + first;
}

}  // namespace tsun::lanes
