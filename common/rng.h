#pragma once
// Seeded random numbers. Every random source derives from the run's seed
// through Derive(), so streams are independent and reproducible.

#include <cstdint>
#include <random>

namespace sb {

/// SplitMix64 step: a well-mixed 64-bit value from any input.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Seed of sub-stream `stream` of run seed `seed` (e.g. camera noise, match k).
constexpr std::uint64_t Derive(std::uint64_t seed, std::uint64_t stream) {
  return SplitMix64(seed ^ SplitMix64(stream + 0x632be59bd9b4e019ull));
}

/// The generator used everywhere (same sequence on every platform).
using Rng = std::mt19937_64;

/// Uniform double in [lo, hi) with a platform-independent formula
/// (std::uniform_real_distribution is implementation-defined).
inline double Uniform(Rng& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

/// Standard normal by Box-Muller (platform-independent, unlike std::normal_distribution).
double Gaussian(Rng& rng);

}  // namespace sb
