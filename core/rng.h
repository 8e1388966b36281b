// Bit-portable random numbers. Every random draw in the project (env resets, goal sampling,
// relabelling, exploration noise, option sampling, minibatch shuffles) comes from an Rng derived
// from the run seed by a named stream, so results never depend on the standard library's
// distributions and every stream can be checkpointed as six integers (State()).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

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

  // Checkpointing: the full state, including the cached normal: the four xoshiro words, whether a
  // normal is cached (0 or 1) and the cached normal's bit pattern. Checkpoints and snapshots go
  // through RngToJson/RngFromJson (or RngFromState) below, never through these directly.
  std::array<uint64_t, 6> State() const;
  void SetState(const std::array<uint64_t, 6>& state);

 private:
  std::array<uint64_t, 4> s_{};
  bool has_cached_normal_ = false;
  double cached_normal_ = 0.0;
};

// The one checkpoint form of a stream: State() as a JSON array of six unsigned integers.
nlohmann::json RngToJson(const Rng& rng);
// Strict readers: anything that State() cannot have produced (not six unsigned integers, the four
// generator words all zero, a cached flag other than 0 or 1, a cached normal that is not finite)
// throws UserError "<what>: corrupt random state: <why>", so `what` names the file and field.
Rng RngFromJson(const nlohmann::json& state, const std::string& what);
Rng RngFromState(const std::vector<uint64_t>& state, const std::string& what);

uint64_t SplitMix64(uint64_t& state);
uint64_t HashName(const std::string& name);  // FNV-1a, stable across platforms

}  // namespace optionher
