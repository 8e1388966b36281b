#include "plugins/option_critic/optimisers.h"

#include <string>

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher::oc {

Optimisers::Optimisers(std::size_t size, bool shared, double epsilon) {
  const int count = shared ? 1 : 4;
  for (int i = 0; i < count; ++i) adams_.emplace_back(size, 0.9, 0.999, epsilon);
}

void Optimisers::Save(CheckpointWriter& out) const {
  out.Int("adam.count", static_cast<int64_t>(adams_.size()));
  for (std::size_t i = 0; i < adams_.size(); ++i) {
    const std::string prefix = "adam." + std::to_string(i);
    out.Int(prefix + ".t", adams_[i].steps());
    out.Floats(prefix + ".m", adams_[i].m().data(), adams_[i].size());
    out.Floats(prefix + ".v", adams_[i].v().data(), adams_[i].size());
  }
}

void Optimisers::Load(const CheckpointReader& in) {
  const int64_t count = in.Int("adam.count");
  if (count != static_cast<int64_t>(adams_.size())) {
    throw UserError(fmt::format("checkpoint '{}' holds {} Adam optimiser(s) but this run uses {} (shared_adam "
                                "differs); resume with the manifest that wrote it",
                                in.path(), count, adams_.size()));
  }
  for (std::size_t i = 0; i < adams_.size(); ++i) {
    const std::string prefix = "adam." + std::to_string(i);
    AlignedVector<float> m(adams_[i].size()), v(adams_[i].size());
    in.Floats(prefix + ".m", m.data(), m.size());
    in.Floats(prefix + ".v", v.data(), v.size());
    adams_[i].SetState(in.Int(prefix + ".t"), m.data(), v.data());
  }
}

}  // namespace optionher::oc
