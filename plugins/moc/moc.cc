#include "plugins/moc/moc.h"

#include <algorithm>

#include "core/registry.h"
#include "plugins/moc/occupancy.h"

namespace optionher::moc {

MocLearner::MocLearner(const Params& params, AlgorithmContext context)
    : OptionCriticLearner("moc", oc::OptionCriticConfig::FromParams(params), std::move(context)),
      eta_(params.Double("eta")),
      unbounded_importance_ratios_(params.Bool("unbounded_importance_ratios")) {}

Schema MocLearner::MakeSchema() {
  Schema schema = oc::OptionCriticSchema(/*interest_default=*/false);
  schema.push_back(Range(DoubleParam("eta", 0.1,
                                     "probability, drawn once per iteration, that the occupancy weights are used "
                                     "(otherwise only the executed option learns from each row)"),
                         0, 1));
  schema.push_back(BoolParam("unbounded_importance_ratios", true,
                             "fidelity: the importance ratios ρ enter the PPO ratio and the value-loss weight "
                             "untruncated; false truncates them at 1 (log ρ ≤ 0), as truncated importance sampling "
                             "does"));
  return schema;
}

void MocLearner::UpdateIntraOptionPolicies(const UpdateInputs& in, oc::PpoStats* stats, nlohmann::json* metrics) {
  const oc::RowBuffer& rows = in.batch.rows;
  const int n = rows.size(), options = config().options;

  // η: one coin per iteration, not per row.
  const bool use_occupancy = algorithm_random().Bernoulli(eta_);
  (*metrics)["eta_coin"] = use_occupancy ? 1 : 0;

  // Weights and ratios come from the pre-update network and normaliser.
  std::vector<float> logp(static_cast<size_t>(n) * options);
  backend().ActionLogProbs(old_network(), in.z_before.data(), rows.actions.data(), n, logp.data());
  const OccupancyCorrection correction = ComputeOccupancyCorrection(in.batch, in.values, logp.data(), use_occupancy);
  // The largest importance log-ratio that carries weight: exp of it scales the value loss.
  float max_log_ratio = 0.0f;
  for (size_t i = 0; i < correction.log_ratio.size(); ++i) {
    if (correction.weight[i] > 0.0f) max_log_ratio = std::max(max_log_ratio, correction.log_ratio[i]);
  }
  (*metrics)["max_log_ratio"] = max_log_ratio;
  if (use_occupancy) NoteImportanceLogRatio(max_log_ratio);

  // Every option trains on all N rows with the executed option's advantage and return.
  const std::vector<float> advantage(in.advantages.option.begin(), in.advantages.option.end());
  const std::vector<float> target(in.advantages.target.begin(), in.advantages.target.end());
  std::vector<float> log_ratio, weight;
  for (int o = 0; o < options; ++o) {
    OptionColumn(correction, o, !unbounded_importance_ratios_, &log_ratio, &weight);
    const oc::PpoDataset data = MakeDataset(rows.states.data(), rows.actions.data(), advantage.data(), target.data(),
                                            n, o, log_ratio.data(), weight.data());
    TrainOption(data, o, stats);
  }
}

std::string MocLearner::DivergenceAdvice() const {
  const std::string base = OptionCriticLearner::DivergenceAdvice();
  if (!unbounded_importance_ratios_) return base;
  return "set algorithm.unbounded_importance_ratios=false" + (base.empty() ? "" : " and " + base.substr(4));
}

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "moc",
                              "Multi-updates Option-Critic: every option learns from every row, weighted by its "
                              "occupancy probability",
                              MocLearner::MakeSchema()}
                       .WithTestParams({{"horizon", 23}, {"epochs", 1}, {"minibatch", 8}, {"hidden", 8}}),
                   [](const Params& params, AlgorithmContext context) -> std::unique_ptr<Algorithm> {
                     return std::make_unique<MocLearner>(params, std::move(context));
                   });

}  // namespace optionher::moc
