// The one seeded stream of the project: keys that name what a stream is for (splitmix64 mixes), and draws
// from std::mt19937_64 that mean the same on every standard library. Every seeded RNG of the planner
// (grasp candidates, IK seeds, exploration, OMPL's samplers) is built from these.
//
// std::mt19937_64's output is fixed by the C++ standard, but std::uniform_real_distribution,
// std::uniform_int_distribution and std::shuffle are implementation-defined: the same seed gave other
// candidate orders and exploration draws under libc++ than under libstdc++. Everything seeded in the
// planner draws through these instead.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "models/content_hash.h"

namespace switchopt {

// splitmix64's output function: a bijection of 64-bit words in which every input bit affects every output
// bit, so nearby keys (consecutive candidate indices, seeds 0, 1, 2) give unrelated streams.
inline uint64_t SplitMixFinalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One splitmix64 step from state x (the golden-ratio increment, then the output function).
inline uint64_t SplitMix64(uint64_t x) { return SplitMixFinalize(x + 0x9E3779B97F4A7C15ull); }

// A key of two keys (a stream seed and what it is for); not symmetric: MixSeed(a, b) != MixSeed(b, a).
inline uint64_t MixSeed(uint64_t a, uint64_t b) {
  return SplitMixFinalize(a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull);
}

// A key from a name ("ompl", an object id): FNV-1a 64, the same function that fingerprints input files.
inline uint64_t HashString(const std::string& s) { return ContentHashValue(s); }

// Uniform in [lo, hi): the top 53 bits of one 64-bit draw, exactly the mantissa of a double.
inline double UniformDraw(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform integer in [0, n), n >= 1: rejection of the top partial range, so no modulo bias.
inline uint64_t UniformIndex(std::mt19937_64& rng, uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // a multiple of n
  for (;;)
    if (const uint64_t x = rng(); x < limit) return x % n;
}

// Fisher-Yates: every permutation equally likely, one draw per position from the back.
template <typename T>
void SeededShuffle(std::vector<T>* items, std::mt19937_64& rng) {
  for (size_t i = items->size(); i > 1; --i) std::swap((*items)[i - 1], (*items)[UniformIndex(rng, i)]);
}

}  // namespace switchopt
