// Save/Load of the ddpg learner: one file, `ddpg.ckpt`, holding a LibTorch archive (networks,
// target networks, both Adam states, normalisers, random streams, counters, the env snapshot and
// the whole replay buffer) behind a header with its size and an FNV-1a checksum, so that a
// truncated or altered file is refused before LibTorch parses it.
#include <cstring>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "plugins/ddpg/ddpg.h"

namespace optionher::ddpg {

namespace {

const char* kFile = "ddpg.ckpt";
const char kMagic[8] = {'O', 'H', 'D', 'D', 'P', 'G', '0', '1'};
constexpr int64_t kFormat = 1;

torch::Tensor Doubles(const std::vector<double>& v) {
  return torch::from_blob(const_cast<double*>(v.data()), {static_cast<int64_t>(v.size())}, torch::kFloat64).clone();
}

std::vector<double> ToDoubles(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat64).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

torch::Tensor Ints(const std::vector<int64_t>& v) {
  return torch::from_blob(const_cast<int64_t*>(v.data()), {static_cast<int64_t>(v.size())}, torch::kInt64).clone();
}

std::vector<int64_t> ToInts(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kInt64).contiguous();
  return std::vector<int64_t>(c.data_ptr<int64_t>(), c.data_ptr<int64_t>() + c.numel());
}

void WriteRng(torch::serialize::OutputArchive& out, const std::string& name, const Rng& rng) {
  const auto s = rng.State();
  out.write("rng." + name, Ints(std::vector<int64_t>(s.begin(), s.end())));
}

void WriteModule(torch::serialize::OutputArchive& out, const std::string& name, const torch::nn::Module& module) {
  torch::serialize::OutputArchive sub;
  module.save(sub);
  out.write(name, sub);
}

void WriteAdam(torch::serialize::OutputArchive& out, const std::string& name, const torch::optim::Adam& adam) {
  torch::serialize::OutputArchive sub;
  adam.save(sub);
  out.write(name, sub);
}

void WriteNormaliser(torch::serialize::OutputArchive& out, const std::string& name, const ClippedNormaliser& n) {
  out.write(name + ".sum", Doubles(n.sum()));
  out.write(name + ".sumsq", Doubles(n.sumsq()));
  out.write(name + ".count", Doubles({n.count()}));
}

// The replay buffer, flat: per episode its length; per state (L + 1 of them) the observation and
// the achieved goal; per episode its goal; per step the action, both rewards and the terminal flag.
// The transitions are rebuilt from these on load (next parts are the following state's).
void WriteReplay(torch::serialize::OutputArchive& out, const EpisodeReplay& replay) {
  std::vector<int64_t> lengths, terminated;
  std::vector<double> obs, achieved, desired, action, reward, env_reward;
  for (int i = 0; i < replay.episodes(); ++i) {
    const StoredEpisode& e = replay.episode(i);
    lengths.push_back(e.length());
    desired.insert(desired.end(), e.steps[0].desired.begin(), e.steps[0].desired.end());
    for (int t = 0; t <= e.length(); ++t) {
      const HindsightTransition& s = e.steps[t];
      obs.insert(obs.end(), s.obs.begin(), s.obs.end());
      achieved.insert(achieved.end(), s.achieved.begin(), s.achieved.end());
      if (t == e.length()) break;
      action.insert(action.end(), s.action.begin(), s.action.end());
      env_reward.push_back(s.env_reward);
      reward.push_back(e.rewards[t]);
      terminated.push_back(e.terminated[t]);
    }
  }
  out.write("replay.lengths", Ints(lengths));
  out.write("replay.obs", Doubles(obs));
  out.write("replay.achieved", Doubles(achieved));
  out.write("replay.desired", Doubles(desired));
  out.write("replay.action", Doubles(action));
  out.write("replay.env_reward", Doubles(env_reward));
  out.write("replay.reward", Doubles(reward));
  out.write("replay.terminated", Ints(terminated));
}

class Reader {
 public:
  Reader(torch::serialize::InputArchive& in, std::string path) : in_(in), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

  torch::Tensor Tensor(const std::string& key) {
    torch::Tensor t;
    if (!in_.try_read(key, t)) Fail("has no '" + key + "'");
    return t;
  }
  std::vector<double> DoubleVector(const std::string& key, int64_t expected = -1) {
    std::vector<double> v = ToDoubles(Tensor(key));
    if (expected >= 0 && static_cast<int64_t>(v.size()) != expected) Fail("has a '" + key + "' of the wrong size");
    return v;
  }
  std::vector<int64_t> IntVector(const std::string& key, int64_t expected = -1) {
    std::vector<int64_t> v = ToInts(Tensor(key));
    if (expected >= 0 && static_cast<int64_t>(v.size()) != expected) Fail("has a '" + key + "' of the wrong size");
    return v;
  }
  int64_t Int(const std::string& key) {
    c10::IValue v;
    if (!in_.try_read(key, v) || !v.isInt()) Fail("has no integer '" + key + "'");
    return v.toInt();
  }
  std::string Text(const std::string& key) {
    c10::IValue v;
    if (!in_.try_read(key, v) || !v.isString()) Fail("has no text '" + key + "'");
    return v.toStringRef();
  }
  void Sub(const std::string& key, torch::serialize::InputArchive* sub) {
    if (!in_.try_read(key, *sub)) Fail("has no '" + key + "'");
  }
  void Rng(const std::string& name, optionher::Rng* rng) {
    const std::vector<int64_t> v = IntVector("rng." + name, 6);
    std::array<uint64_t, 6> state;
    for (int i = 0; i < 6; ++i) state[i] = static_cast<uint64_t>(v[i]);
    rng->SetState(state);
  }
  void Normaliser(const std::string& name, ClippedNormaliser* n) {
    std::vector<double> sum = DoubleVector(name + ".sum", n->dim()), sumsq = DoubleVector(name + ".sumsq", n->dim());
    const std::vector<double> count = DoubleVector(name + ".count", 1);
    if (!n->SetState(std::move(sum), std::move(sumsq), count[0])) Fail("has a malformed '" + name + "'");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw UserError(fmt::format("checkpoint '{}' {}: it is damaged or was written by another build; delete the run "
                                "folder's checkpoints to start over",
                                path_, what));
  }

 private:
  torch::serialize::InputArchive& in_;
  std::string path_;
};

std::vector<StoredEpisode> ReadReplay(Reader& in, const EnvSpec& spec) {
  const std::vector<int64_t> lengths = in.IntVector("replay.lengths");
  int64_t steps = 0;
  for (const int64_t l : lengths) {
    if (l < 1 || l > (int64_t{1} << 40)) in.Fail("has a malformed replay buffer");
    steps += l;
  }
  const int64_t episodes = static_cast<int64_t>(lengths.size()), states = steps + episodes;
  const std::vector<double> obs = in.DoubleVector("replay.obs", states * spec.obs_dim);
  const std::vector<double> achieved = in.DoubleVector("replay.achieved", states * spec.goal_dim);
  const std::vector<double> desired = in.DoubleVector("replay.desired", episodes * spec.goal_dim);
  const std::vector<double> action = in.DoubleVector("replay.action", steps * spec.action_dim);
  const std::vector<double> env_reward = in.DoubleVector("replay.env_reward", steps);
  const std::vector<double> reward = in.DoubleVector("replay.reward", steps);
  const std::vector<int64_t> terminated = in.IntVector("replay.terminated", steps);
  const auto slice = [](const std::vector<double>& v, int64_t row, int dim) {
    return std::vector<double>(v.begin() + row * dim, v.begin() + (row + 1) * dim);
  };
  std::vector<StoredEpisode> out(lengths.size());
  int64_t state = 0, step = 0;
  for (int64_t e = 0; e < episodes; ++e) {
    StoredEpisode& ep = out[e];
    const std::vector<double> goal = slice(desired, e, spec.goal_dim);
    for (int64_t t = 0; t < lengths[e]; ++t, ++state, ++step) {
      HindsightTransition tr;
      tr.obs = slice(obs, state, spec.obs_dim);
      tr.achieved = slice(achieved, state, spec.goal_dim);
      tr.desired = goal;
      tr.next_obs = slice(obs, state + 1, spec.obs_dim);
      tr.next_achieved = slice(achieved, state + 1, spec.goal_dim);
      tr.env_reward = env_reward[step];
      tr.action = slice(action, step, spec.action_dim);
      ep.steps.push_back(std::move(tr));
      ep.rewards.push_back(reward[step]);
      ep.terminated.push_back(terminated[step] != 0 ? 1 : 0);
    }
    ++state;  // the final state, s_L
    AddSentinel(&ep, spec.action_dim);
  }
  return out;
}

void SetLearningRate(torch::optim::Adam& adam, double lr) {
  for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

}  // namespace

void DdpgLearner::Save(const std::string& dir) const {
  torch::serialize::OutputArchive out;
  out.write("format", c10::IValue(kFormat));
  out.write("config", c10::IValue(ConfigFingerprint()));
  out.write("iterations", c10::IValue(static_cast<int64_t>(iterations_)));
  out.write("env_steps", c10::IValue(static_cast<int64_t>(env_steps_)));
  out.write("env_started", c10::IValue(static_cast<int64_t>(env_started_)));
  out.write("env", c10::IValue(env_->Snapshot().dump()));
  WriteModule(out, "actor", *actor_);
  WriteModule(out, "critic", *critic_);
  WriteModule(out, "target_actor", *target_actor_);
  WriteModule(out, "target_critic", *target_critic_);
  WriteAdam(out, "actor_adam", *actor_adam_);
  WriteAdam(out, "critic_adam", *critic_adam_);
  WriteNormaliser(out, "obs_norm", obs_norm_);
  WriteNormaliser(out, "goal_norm", goal_norm_);
  WriteRng(out, "explore", explore_random_);
  WriteRng(out, "replay", replay_random_);
  WriteRng(out, "normaliser", normaliser_random_);
  WriteRng(out, "buffer", buffer_random_);
  WriteReplay(out, replay_);
  std::ostringstream payload_stream;
  out.save_to(payload_stream);
  const std::string payload = payload_stream.str();
  const uint64_t size = payload.size(), hash = HashName(payload);
  std::string file(kMagic, sizeof(kMagic));
  file.append(reinterpret_cast<const char*>(&size), sizeof(size));
  file.append(reinterpret_cast<const char*>(&hash), sizeof(hash));
  file += payload;
  WriteFileAtomic((std::filesystem::path(dir) / kFile).string(), file);
}

void DdpgLearner::Load(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / kFile).string();
  const std::string file = ReadFile(path);
  const auto damaged = [&path](const std::string& what) {
    return UserError(fmt::format("checkpoint '{}' {}: it is damaged; delete the run folder's checkpoints to start over",
                                 path, what));
  };
  constexpr size_t kHeader = sizeof(kMagic) + 2 * sizeof(uint64_t);
  if (file.size() < kHeader || std::memcmp(file.data(), kMagic, sizeof(kMagic)) != 0) {
    throw damaged("is not a ddpg checkpoint");
  }
  uint64_t size = 0, hash = 0;
  std::memcpy(&size, file.data() + sizeof(kMagic), sizeof(size));
  std::memcpy(&hash, file.data() + sizeof(kMagic) + sizeof(size), sizeof(hash));
  if (size != file.size() - kHeader) throw damaged("is truncated or has trailing bytes");
  const std::string payload = file.substr(kHeader);
  if (HashName(payload) != hash) throw damaged("fails its checksum");

  torch::serialize::InputArchive archive;
  std::istringstream payload_stream(payload);
  try {
    archive.load_from(payload_stream);
  } catch (const c10::Error& e) {
    throw damaged("cannot be read by LibTorch");
  }
  Reader in(archive, path);
  if (in.Int("format") != kFormat) {
    in.Fail(fmt::format("has format {}, this build reads format {}", in.Int("format"), kFormat));
  }
  if (in.Text("config") != ConfigFingerprint()) {
    throw UserError(fmt::format("checkpoint '{}' was written by a different learner configuration:\n  checkpoint: "
                                "{}\n  this run:   {}\nresume with the manifest that wrote it, or start a fresh run",
                                path, in.Text("config"), ConfigFingerprint()));
  }
  // Everything but the networks is read and checked before any of the learner's state changes.
  std::vector<StoredEpisode> replay = ReadReplay(in, context_.env_spec);
  ClippedNormaliser obs_norm = obs_norm_, goal_norm = goal_norm_;
  in.Normaliser("obs_norm", &obs_norm);
  in.Normaliser("goal_norm", &goal_norm);
  Rng explore, replay_random, normaliser_random, buffer_random;
  in.Rng("explore", &explore);
  in.Rng("replay", &replay_random);
  in.Rng("normaliser", &normaliser_random);
  in.Rng("buffer", &buffer_random);
  nlohmann::json env = nlohmann::json::parse(in.Text("env"), nullptr, false);
  if (env.is_discarded()) in.Fail("has a malformed env snapshot");
  const int64_t iterations = in.Int("iterations"), env_steps = in.Int("env_steps"), env_started = in.Int("env_started");

  torch::serialize::InputArchive actor, critic, target_actor, target_critic, actor_adam, critic_adam;
  in.Sub("actor", &actor);
  in.Sub("critic", &critic);
  in.Sub("target_actor", &target_actor);
  in.Sub("target_critic", &target_critic);
  in.Sub("actor_adam", &actor_adam);
  in.Sub("critic_adam", &critic_adam);
  try {
    actor_->load(actor);
    critic_->load(critic);
    target_actor_->load(target_actor);
    target_critic_->load(target_critic);
    actor_adam_->load(actor_adam);
    critic_adam_->load(critic_adam);
  } catch (const c10::Error& e) {
    in.Fail("holds networks or optimiser states that do not fit this learner");
  }
  SetLearningRate(*actor_adam_, config_.actor_lr);
  SetLearningRate(*critic_adam_, config_.critic_lr);
  env_->Restore(env);
  replay_.Restore(std::move(replay));
  obs_norm_ = obs_norm;
  goal_norm_ = goal_norm;
  explore_random_ = explore;
  replay_random_ = replay_random;
  normaliser_random_ = normaliser_random;
  buffer_random_ = buffer_random;
  iterations_ = static_cast<int>(iterations);
  env_steps_ = env_steps;
  env_started_ = env_started != 0;
}

}  // namespace optionher::ddpg
