// LibTorch autograd versions of the option-critic network and losses, written straight from
// the formulas, against which the hand-written kernels are checked (test support only).
#pragma once

#include <vector>

#include "plugins/option_critic/parameter_layout.h"

namespace optionher::oc::reference {

struct LossAndGradient {
  double loss = 0.0;
  std::vector<float> grad;  // same layout as the flat parameter vector
};

struct Outputs {
  std::vector<float> q, beta, omega, interest, pi_i, value;  // [j * options + o] / [j]
};

// `z` is count × input, row-major (the kernels' column-major input × count).
Outputs Evaluate(const ParameterLayout& layout, const std::vector<float>& params, const std::vector<float>& z,
                 int count, bool interest);
std::vector<float> LogProbs(const ParameterLayout& layout, const std::vector<float>& params,
                            const std::vector<float>& z, const std::vector<float>& actions, int count, int option);

struct PpoInputs {
  std::vector<float> z, actions, advantage, target, logp_old, log_ratio, weight;
  int count = 0;
};
// Returns policy + entropy + value loss and its gradient.
LossAndGradient Ppo(const ParameterLayout& layout, const std::vector<float>& params, const PpoInputs& in, int option,
                    float clip, float entropy_coef, double* policy, double* value, double* entropy);

LossAndGradient Termination(const ParameterLayout& layout, const std::vector<float>& params,
                            const std::vector<float>& z, int count, const std::vector<int>& prev_option,
                            const std::vector<float>& advantage);

struct OptionPolicyInputs {
  std::vector<float> z, beta_prev, advantage, fixed;  // fixed: π_Ω (interest loss) or I (Ω loss)
  std::vector<int> option;
  int count = 0;
  float scale = 1.0f;
};
LossAndGradient Interest(const ParameterLayout& layout, const std::vector<float>& params, const OptionPolicyInputs& in);
LossAndGradient PolicyOverOptions(const ParameterLayout& layout, const std::vector<float>& params,
                                  const OptionPolicyInputs& in, float entropy_coef);

}  // namespace optionher::oc::reference
