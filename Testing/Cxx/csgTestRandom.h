// SPDX-License-Identifier: BSD-3-Clause
// Random numbers for the tests that are the same with every standard library: the output of
// std::mt19937_64 is specified by the standard, that of std::uniform_*_distribution and
// std::normal_distribution is not (libstdc++ and libc++ draw differently), so the tests map
// the engine's bits themselves, as the library's own generators do (csgPaperCases).
// VTK-free: the kernel tests and the benchmarks use it too.
#ifndef csgTestRandom_h
#define csgTestRandom_h

#include <cmath>
#include <cstdint>
#include <random>

namespace csgtest
{
/** Uniform in [0, 1): the top 53 bits of one draw. */
inline double Uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1p-53;
}

/** Uniform in [lo, hi). */
inline double Uniform(std::mt19937_64& rng, double lo, double hi)
{
  return lo + (hi - lo) * Uniform(rng);
}

/** Uniform in {0, ..., n - 1} for n > 0; the modulo's bias, under n / 2^64, does not matter. */
inline uint64_t Index(std::mt19937_64& rng, uint64_t n)
{
  return rng() % n;
}

/** Standard normal (Box-Muller from two draws; 1 - u keeps the logarithm finite). */
inline double Normal(std::mt19937_64& rng)
{
  const double u = 1 - Uniform(rng), v = Uniform(rng);
  return std::sqrt(-2 * std::log(u)) * std::cos(6.283185307179586 * v);
}
}

#endif
