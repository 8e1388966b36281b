// The fused backend: forwards to the hand-written kernels, and the name → backend table.
#include <stdexcept>

#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {

namespace {

class FusedBackend final : public UpdateBackend {
 public:
  const char* name() const override { return "fused"; }

  void EvaluateStates(const OptionCriticNetwork& net, const float* z, int count, bool interest,
                      StateValues* out) override {
    oc::EvaluateStates(net, z, count, interest, out);
  }
  void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count,
                      float* out) override {
    oc::ActionLogProbs(net, z, actions, count, out);
  }
  void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, int option,
                      float* out) override {
    oc::ActionLogProbs(net, z, actions, count, option, out);
  }

  PpoLosses PpoLossAndGradient(const OptionCriticNetwork& net, const PpoMinibatch& batch, int option, float clip,
                               float entropy_coef, float* grad, float dual_clip) override {
    return ppo_.LossAndGradient(net, batch, option, clip, entropy_coef, grad, dual_clip);
  }
  double TerminationLossAndGradient(const OptionCriticNetwork& net, const float* z, int count, const int* prev_option,
                                    const float* advantage, float* grad) override {
    return oc::TerminationLossAndGradient(net, z, count, prev_option, advantage, grad);
  }
  double InterestLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                 const float* omega_fixed, float* grad) override {
    return oc::InterestLossAndGradient(net, batch, omega_fixed, grad);
  }
  double PolicyOverOptionsLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                          const float* interest_fixed, float entropy_coef, float* grad) override {
    return oc::PolicyOverOptionsLossAndGradient(net, batch, interest_fixed, entropy_coef, grad);
  }

 private:
  PpoKernel ppo_;  // keeps the minibatch activations between steps
};

}  // namespace

std::unique_ptr<UpdateBackend> MakeFusedBackend() { return std::make_unique<FusedBackend>(); }

const std::vector<std::string>& UpdateBackendNames() {
  static const std::vector<std::string> names = {"fused", "torch"};
  return names;
}

std::unique_ptr<UpdateBackend> MakeUpdateBackend(const std::string& name) {
  if (name == "fused") return MakeFusedBackend();
  if (name == "torch") return MakeTorchBackend();
  throw std::logic_error("unknown option-critic backend '" + name + "'");
}

}  // namespace optionher::oc
