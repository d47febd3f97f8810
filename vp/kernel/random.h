// Deterministic random numbers: the same seed gives the same sequence on every
// host and library (std::uniform_*_distribution does not promise that).
#pragma once

#include <cstdint>
#include <string_view>

namespace vp {

// SplitMix64 (Steele, Lea, Flood 2014): small state, full 64-bit period.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  // An independent stream per named component: seed mixed with the name.
  Random(uint64_t seed, std::string_view stream) : state_(seed ^ fnv1a(stream)) { next(); }

  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n), n > 0, without modulo bias (rejection sampling).
  uint64_t below(uint64_t n) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t v;
    do v = next();
    while (v >= limit);
    return v % n;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  static uint64_t fnv1a(std::string_view s) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (char c : s) h = (h ^ static_cast<uint8_t>(c)) * 0x100000001b3ull;
    return h;
  }

 private:
  uint64_t state_;
};

}  // namespace vp
