// The computation behind an option-critic update, behind one interface with two implementations
// that the learner's `backend` parameter picks at run time:
//   fused — the hand-written Eigen kernels (networks.cc, losses.cc): the fast path;
//   torch — the same network and losses written as LibTorch tensor code, gradients from
//           autograd (torch_backend.cc): the path to edit when a loss or a network changes.
// Both add ∂loss/∂params into a full-size flat gradient that the caller zeroes, and the learner
// feeds it to the same shared Adam, so the backends differ only in float rounding
// (docs/LEARNER_BACKENDS.md). Acting in the rollout stays on the fused kernels in both.
// This header is LibTorch-free.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plugins/option_critic/losses.h"
#include "plugins/option_critic/networks.h"

namespace optionher::oc {

class UpdateBackend {
 public:
  virtual ~UpdateBackend() = default;
  virtual const char* name() const = 0;

  // Full-batch inference for the update (the advantages, MOC's occupancy weights, log π_old).
  // `z` is input × count, column-major; see networks.h.
  virtual void EvaluateStates(const OptionCriticNetwork& net, const float* z, int count, bool interest,
                              StateValues* out) = 0;
  // log π_o(a_j | s_j) for every option (out[j * options + o]) / for one option (out[j]).
  virtual void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count,
                              float* out) = 0;
  virtual void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count,
                              int option, float* out) = 0;

  // The four losses and their gradients, as documented in losses.h.
  virtual PpoLosses PpoLossAndGradient(const OptionCriticNetwork& net, const PpoMinibatch& batch, int option,
                                       float clip, float entropy_coef, float* grad, float dual_clip) = 0;
  virtual double TerminationLossAndGradient(const OptionCriticNetwork& net, const float* z, int count,
                                            const int* prev_option, const float* advantage, float* grad) = 0;
  virtual double InterestLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                         const float* omega_fixed, float* grad) = 0;
  virtual double PolicyOverOptionsLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                                  const float* interest_fixed, float entropy_coef, float* grad) = 0;
};

// The names `MakeUpdateBackend` accepts, the default first.
const std::vector<std::string>& UpdateBackendNames();
// Throws std::logic_error on a name not in UpdateBackendNames() (the schema has checked it).
std::unique_ptr<UpdateBackend> MakeUpdateBackend(const std::string& name);

// The implementations (fused_backend.cc, torch_backend.cc).
std::unique_ptr<UpdateBackend> MakeFusedBackend();
std::unique_ptr<UpdateBackend> MakeTorchBackend();

}  // namespace optionher::oc
