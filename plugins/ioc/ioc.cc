#include "plugins/ioc/ioc.h"

#include "core/registry.h"

namespace optionher::ioc {

IocLearner::IocLearner(const Params& params, AlgorithmContext context)
    : OptionCriticLearner("ioc", oc::OptionCriticConfig::FromParams(params), std::move(context)),
      datasets_(static_cast<int>(params.Int("options")), static_cast<int>(params.Int("min_batch")),
                params.Bool("reuse_dataset_at_exact_min_batch")) {}

Schema IocLearner::MakeSchema() {
  Schema schema = oc::OptionCriticSchema(/*interest_default=*/true);
  schema.push_back(Range(IntParam("min_batch", 160,
                                  "an option with fewer rows than this trains on (or waits for) rows kept from "
                                  "earlier iterations"),
                         1, 1 << 24));
  schema.push_back(BoolParam("reuse_dataset_at_exact_min_batch", true,
                             "fidelity: when a row count hits min_batch exactly, train on the last training set "
                             "bound (possibly another option's)"));
  return schema;
}

void IocLearner::UpdateIntraOptionPolicies(const UpdateInputs& in, oc::PpoStats* stats, nlohmann::json* metrics) {
  const oc::RowBuffer& rows = in.batch.rows;
  const int options = config().options;
  int trained = 0;
  for (int o = 0; o < options; ++o) {
    OptionRows current;
    current.state_dim = rows.state_dim;
    current.action_dim = rows.action_dim;
    for (int t = 0; t < rows.size(); ++t) {
      if (rows.option[t] != o) continue;
      current.states.insert(current.states.end(), rows.state(t), rows.state(t) + rows.state_dim);
      current.actions.insert(current.actions.end(), rows.actions.begin() + static_cast<long>(t) * rows.action_dim,
                             rows.actions.begin() + static_cast<long>(t + 1) * rows.action_dim);
      current.advantage.push_back(static_cast<float>(in.advantages.option[t]));
      current.target.push_back(static_cast<float>(in.advantages.target[t]));
    }
    const auto selected = datasets_.Select(o, std::move(current));
    if (!selected) continue;
    ++trained;
    const oc::PpoDataset data = MakeDataset(selected->states.data(), selected->actions.data(),
                                            selected->advantage.data(), selected->target.data(), selected->size(), o);
    TrainOption(data, o, stats);
  }
  (*metrics)["options_trained"] = trained;
}

void IocLearner::SaveAlgorithmState(oc::CheckpointWriter& out) const { datasets_.Save(out); }

void IocLearner::LoadAlgorithmState(const oc::CheckpointReader& in) {
  datasets_.Load(in, network().shape().input, network().shape().actions);
}

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "ioc",
                              "Interest Option-Critic: per-option PPO updates, options drawn from interest-weighted "
                              "π_Ω",
                              IocLearner::MakeSchema()}
                       .WithTestParams({{"horizon", 23}, {"epochs", 1}, {"minibatch", 8}, {"hidden", 8}, {"min_batch", 4}}),
                   [](const Params& params, AlgorithmContext context) -> std::unique_ptr<Algorithm> {
                     return std::make_unique<IocLearner>(params, std::move(context));
                   });

}  // namespace optionher::ioc
