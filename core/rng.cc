#include "core/rng.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace optionher {

namespace {
inline uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t HashName(const std::string& name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

Rng Rng::Stream(uint64_t seed, const std::string& name) {
  uint64_t mix = seed ^ Rotl(HashName(name), 17);
  return Rng(SplitMix64(mix));
}

void Rng::Seed(uint64_t seed) {
  uint64_t sm = seed;
  for (auto& word : s_) word = SplitMix64(sm);
  has_cached_normal_ = false;
  cached_normal_ = 0.0;
}

uint64_t Rng::NextU64() {
  const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

long long Rng::UniformInt(long long lo, long long hi) {
  if (hi <= lo) throw std::invalid_argument("Rng::UniformInt: empty range");
  const uint64_t range = static_cast<uint64_t>(hi - lo);
  // Rejection sampling removes modulo bias.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  uint64_t x;
  do {
    x = NextU64();
  } while (x >= limit);
  return lo + static_cast<long long>(x % range);
}

double Rng::Normal() {
  if (has_cached_normal_) {
    has_cached_normal_ = false;
    return cached_normal_;
  }
  double u1 = Uniform();
  while (u1 <= 0.0) u1 = Uniform();
  const double u2 = Uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  cached_normal_ = r * std::sin(kTwoPi * u2);
  has_cached_normal_ = true;
  return r * std::cos(kTwoPi * u2);
}

std::vector<int> Rng::Permutation(int n) {
  std::vector<int> p(n);
  for (int i = 0; i < n; ++i) p[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(p[i], p[UniformInt(0, i + 1)]);
  return p;
}

std::array<uint64_t, 6> Rng::State() const {
  uint64_t cached_bits;
  std::memcpy(&cached_bits, &cached_normal_, sizeof cached_bits);
  return {s_[0], s_[1], s_[2], s_[3], has_cached_normal_ ? 1ULL : 0ULL, cached_bits};
}

void Rng::SetState(const std::array<uint64_t, 6>& state) {
  for (int i = 0; i < 4; ++i) s_[i] = state[i];
  has_cached_normal_ = state[4] != 0;
  std::memcpy(&cached_normal_, &state[5], sizeof cached_normal_);
}

nlohmann::json RngToJson(const Rng& rng) { return rng.State(); }

Rng RngFromState(const std::vector<uint64_t>& state, const std::string& what) {
  const auto corrupt = [&](const std::string& why) {
    return UserError(fmt::format("{}: corrupt random state: {}", what, why));
  };
  if (state.size() != 6) throw corrupt(fmt::format("{} integers, expected 6", state.size()));
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    throw corrupt("the four generator words are all zero");
  }
  if (state[4] > 1) throw corrupt(fmt::format("the cached-normal flag is {}, expected 0 or 1", state[4]));
  double cached;
  std::memcpy(&cached, &state[5], sizeof cached);
  if (state[4] == 1 && !std::isfinite(cached)) throw corrupt("the cached normal is not finite");
  std::array<uint64_t, 6> words;
  std::copy(state.begin(), state.end(), words.begin());
  Rng rng;
  rng.SetState(words);
  return rng;
}

Rng RngFromJson(const nlohmann::json& state, const std::string& what) {
  if (!state.is_array()) throw UserError(fmt::format("{}: corrupt random state: not a list of 6 integers", what));
  std::vector<uint64_t> words;
  for (const auto& word : state) {
    // Text parses non-negative integers as unsigned; a JSON built in memory may hold them signed.
    if (!word.is_number_integer() || (!word.is_number_unsigned() && word.get<int64_t>() < 0)) {
      throw UserError(fmt::format("{}: corrupt random state: {} is not an unsigned integer", what, word.dump()));
    }
    words.push_back(word.get<uint64_t>());
  }
  return RngFromState(words, what);
}

}  // namespace optionher
