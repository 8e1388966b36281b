#include "plugins/option_critic/normc.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace optionher::oc {

void NormcInit(const std::vector<int>& shape, float std, bool over_option_axis, Rng& rng, float* out) {
  if (shape.empty()) throw std::invalid_argument("NormcInit: empty shape");
  std::size_t total = 1;
  for (int d : shape) total *= static_cast<std::size_t>(d);
  // Draw in float, as the reference casts its float64 draws to float32 before rescaling.
  for (std::size_t i = 0; i < total; ++i) out[i] = static_cast<float>(rng.Normal());

  // Rescales, in each of `groups` consecutive blocks, the `stride` vectors of `length` elements
  // spaced `stride` apart (the vectors along the block's first axis).
  auto normalise = [&](std::size_t groups, std::size_t length, std::size_t stride) {
    for (std::size_t g = 0; g < groups; ++g) {
      float* block = out + g * length * stride;
      for (std::size_t c = 0; c < stride; ++c) {
        double sq = 0.0;
        for (std::size_t i = 0; i < length; ++i) sq += double(block[i * stride + c]) * block[i * stride + c];
        const float scale = static_cast<float>(std / std::sqrt(sq));
        for (std::size_t i = 0; i < length; ++i) block[i * stride + c] *= scale;
      }
    }
  };

  const std::size_t axis0 = static_cast<std::size_t>(shape[0]);
  if (shape.size() == 3 && !over_option_axis) {
    const std::size_t in = static_cast<std::size_t>(shape[1]), cols = static_cast<std::size_t>(shape[2]);
    normalise(axis0, in, cols);
  } else {
    normalise(1, axis0, total / axis0);
  }
}

}  // namespace optionher::oc
