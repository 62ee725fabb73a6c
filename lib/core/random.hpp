#pragma once
// Stream-keyed random numbers: every (seed, purpose, index) names its own generator, so that trial k
// of a sweep, or one stage of a run, reproduces on its own. Boost.Random's engines and distributions
// give the same numbers on every platform, unlike the standard library's distributions.
#include <boost/random/mersenne_twister.hpp>
#include <cstdint>

namespace hardpack {

// SplitMix64 finaliser: a bijective mix with full avalanche, used only to derive seeds.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

enum class RandomStream : std::uint64_t { radii = 1, positions = 2, velocities = 3, monte_carlo = 4, trial = 5, directions = 6,
                                        insertion = 7 };

constexpr std::uint64_t stream_seed(std::uint64_t seed, RandomStream stream, std::uint64_t index = 0) {
  return mix64(mix64(seed) ^ mix64(static_cast<std::uint64_t>(stream) * 0x100000001b3ULL + index));
}

using RandomEngine = boost::random::mt19937_64;

inline RandomEngine make_engine(std::uint64_t seed, RandomStream stream, std::uint64_t index = 0) {
  return RandomEngine(stream_seed(seed, stream, index));
}

}  // namespace hardpack
