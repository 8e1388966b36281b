// `ioc`: Interest Option-Critic (Khetarpal et al.) as the paper's reference code runs it
// without --multi: interest functions on, and each option's policy and
// value heads trained only on the rows it executed, through per-option training sets that
// persist across iterations under the min_batch rule.
#pragma once

#include "core/algorithm.h"
#include "plugins/ioc/option_datasets.h"
#include "plugins/option_critic/option_critic.h"

namespace optionher::ioc {

class IocLearner : public oc::OptionCriticLearner {
 public:
  IocLearner(const Params& params, AlgorithmContext context);
  static Schema MakeSchema();

 private:
  void UpdateIntraOptionPolicies(const UpdateInputs& in, oc::PpoStats* stats, nlohmann::json* metrics) override;
  void SaveAlgorithmState(oc::CheckpointWriter& out) const override;
  void LoadAlgorithmState(const oc::CheckpointReader& in) override;

  OptionDatasets datasets_;
};

}  // namespace optionher::ioc
