#pragma once

// A random stream whose output is the same on every platform and standard
// library: the bits come from std::mt19937_64 (its sequence is fixed by the
// C++ standard) and every mapping to doubles is written here, because the
// standard library's distributions (std::uniform_real_distribution, ...) are
// implementation-defined.

#include <cstdint>
#include <random>
#include <string_view>

namespace herdbench::testset {

/// 64-bit FNV-1a hash of a text (stable across platforms).
inline std::uint64_t HashText(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// SplitMix64 finaliser: mixes a and b into one well-spread 64-bit seed.
inline std::uint64_t MixSeed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a + 0x9e3779b97f4a7c15ull * (b + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one draw times 2^-53.
  double Unit() {
    return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  }
  /// Uniform in [low, high).
  double Uniform(double low, double high) {
    return low + (high - low) * Unit();
  }
  /// Uniform integer in [0, count), count >= 1 (multiply-shift on the top
  /// 32 bits: bias below 2^-32 * count, irrelevant here).
  int Index(int count) {
    const std::uint64_t top = engine_() >> 32;
    return static_cast<int>((top * static_cast<std::uint64_t>(count)) >> 32);
  }
  /// A draw that is true with probability p.
  bool Chance(double p) { return Unit() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace herdbench::testset
