// Generalised advantage estimation along a row sequence, and advantage standardisation.
#pragma once

#include <cstdint>
#include <vector>

namespace optionher::oc {

// For rows t = 0..N−1 with values v_0..v_N (v_N: the bootstrap state) and cut flags c_0..c_N
// (c_{t+1} = 1 when row t+1 does not continue row t, e.g. it starts an episode):
//   δ_t = r_t + γ·v_{t+1}·(1 − c_{t+1}) − v_t,   A_t = δ_t + γ·λ·(1 − c_{t+1})·A_{t+1}.
std::vector<double> Gae(const std::vector<double>& reward, const std::vector<double>& value,
                        const std::vector<uint8_t>& cut, double gamma, double lambda);

// (x − mean) / std with the population standard deviation, as numpy's x.std().
std::vector<double> Standardise(const std::vector<double>& x);

}  // namespace optionher::oc
