// Bit-portable random numbers. Every random draw in the project (env resets, goal sampling,
// relabelling, exploration noise, option sampling, minibatch shuffles) comes from an Rng derived
// from the run seed by a named stream, so results never depend on the standard library's
// distributions and every stream can be checkpointed as four integers.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace optionher {

// xoshiro256** seeded through splitmix64.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { Seed(seed); }

  // Independent stream for (seed, name): e.g. Rng::Stream(seed, "env.reset").
  static Rng Stream(uint64_t seed, const std::string& name);

  void Seed(uint64_t seed);
  uint64_t NextU64();
  double Uniform();                               // [0, 1), 53 random bits
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi) (hi excluded, like numpy's randint). Requires hi > lo.
  long long UniformInt(long long lo, long long hi);
  double Normal();                                // standard normal (Box–Muller, cached pair)
  bool Bernoulli(double p) { return Uniform() < p; }
  // Fisher–Yates shuffle of [0, n).
  std::vector<int> Permutation(int n);

  // Checkpointing: the full state, including the cached normal.
  std::array<uint64_t, 6> State() const;
  void SetState(const std::array<uint64_t, 6>& state);

 private:
  std::array<uint64_t, 4> s_{};
  bool has_cached_normal_ = false;
  double cached_normal_ = 0.0;
};

uint64_t SplitMix64(uint64_t& state);
uint64_t HashName(const std::string& name);  // FNV-1a, stable across platforms

}  // namespace optionher
