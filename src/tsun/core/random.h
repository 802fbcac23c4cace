// Counter-based random numbers: a value is a pure function of its key (scene seed, stroke id,
// bristle index, sample index...), never of a shared sequence, so results do not depend on
// thread count or on which other frames or strokes were computed.
#pragma once
#include <cstdint>
#include <initializer_list>

namespace tsun {

// The splitmix64 finaliser: a bijective 64-bit mixer with good avalanche.
constexpr uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Hash of an ordered list of counters.
constexpr uint64_t random_bits(std::initializer_list<uint64_t> key) {
  uint64_t h = 0x243f6a8885a308d3ull;
  for (uint64_t k : key) h = mix64(h ^ mix64(k));
  return h;
}

// Uniform in [0, 1), 53 bits.
constexpr double random_uniform(std::initializer_list<uint64_t> key) {
  return static_cast<double>(random_bits(key) >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace tsun
