// `moc`: Multi-updates Option-Critic (Klissarov & Precup), as the paper's reference code runs
// it: every option's policy and value heads are trained on every row,
// weighted by the option-occupancy probability and corrected by importance ratios, with an
// η coin per iteration deciding whether the occupancy weights are used at all.
#pragma once

#include "core/algorithm.h"
#include "plugins/option_critic/option_critic.h"

namespace optionher::moc {

class MocLearner : public oc::OptionCriticLearner {
 public:
  MocLearner(const Params& params, AlgorithmContext context);
  static Schema MakeSchema();

 private:
  void UpdateIntraOptionPolicies(const UpdateInputs& in, oc::PpoStats* stats, nlohmann::json* metrics) override;
  std::string DivergenceAdvice() const override;

  double eta_;
  bool unbounded_importance_ratios_;
};

}  // namespace optionher::moc
