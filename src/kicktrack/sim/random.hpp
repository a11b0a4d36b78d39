#pragma once
// A small deterministic random source for the simulator.
//
// std::normal_distribution and friends are implementation-defined, so the
// same seed could give different kicks with another standard library. The
// simulator promises "same seed -> same bytes", so it draws from
// std::mt19937_64 (whose output sequence the standard fixes) and turns the
// 64-bit words into uniform and normal deviates itself:
//   uniform01: the top 53 bits / 2^53, in [0, 1)
//   normal:    Box-Muller, z = sqrt(-2 ln u1) cos(2 pi u2)  (Box & Muller 1958)
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace kt::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [lo, hi] (inclusive).
  int uniform_int(int lo, int hi) { return lo + static_cast<int>(uniform01() * static_cast<double>(hi - lo + 1)); }
  /// Standard normal deviate.
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  /// True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }
  /// A seed for an independent child stream (so that adding draws in one
  /// part of the simulator does not change the others).
  std::uint64_t child_seed() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace kt::sim
