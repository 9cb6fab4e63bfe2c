// Seeded draws that mean the same on every standard library.
//
// std::mt19937_64's output is fixed by the C++ standard, but std::uniform_real_distribution,
// std::uniform_int_distribution and std::shuffle are implementation-defined: the same seed gave other
// candidate orders and exploration draws under libc++ than under libstdc++. Everything seeded in the
// planner draws through these instead.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace switchopt {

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
