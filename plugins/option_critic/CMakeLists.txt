# The option-critic core shared by the `moc` and `ioc` learners: the five-trunk network with
# hand-written forward/backward kernels (Eigen) and the same network and losses in LibTorch
# autograd (the two update backends), the normaliser, the shared Adam, GAE, the rollout with
# hindsight relabelling, checkpoints, and the `bench learner` and `evaluate` commands.
optionher_plugin(TORCH SOURCES
  parameter_layout.cc
  normc.cc
  networks.cc
  losses.cc
  fused_backend.cc
  torch_backend.cc
  normaliser.cc
  adam.cc
  optimisers.cc
  gae.cc
  batch.cc
  advantages.cc
  rollout.cc
  evaluation.cc
  policy_probe.cc
  ppo_update.cc
  divergence.cc
  diagnostics.cc
  checkpoint_io.cc
  config.cc
  option_critic.cc
  bench_learner.cc
  cmd_evaluate.cc)

# The kernels are small dense products that dispatch-free Eigen code runs near peak; AVX2 + FMA
# roughly halves the update time. Every learner source gets the same flags, and Eigen stays out
# of the learner headers, so no inline Eigen code is compiled two ways.
option(OPTIONHER_LEARNER_AVX2 "compile the learner kernels for AVX2 + FMA when the build machine has them" ON)
if(OPTIONHER_LEARNER_AVX2)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        OPTIONHER_BUILD_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(OPTIONHER_BUILD_HOST_HAS_AVX2)
    target_compile_options(optionher_learners PRIVATE -mavx2 -mfma)
  endif()
endif()
# No precompiled header: it saved nothing measurable per learner file (rollout.cc 15.9 s with or
# without it), and with the Makefile generator each source's PCH flags sit in the library's
# flags.make, so adding any learner file rebuilt the PCH and recompiled every learner file.

set(learner_test_libs optionher_core optionher_plugins optionher_learners)
optionher_test(option_critic_math_test
  SOURCES config_test.cc divergence_test.cc parameter_layout_test.cc normc_test.cc normaliser_test.cc adam_test.cc gae_test.cc advantages_test.cc checkpoint_io_test.cc
  LINK ${learner_test_libs})
optionher_test(option_critic_kernels_test
  SOURCES kernels_test.cc
  LINK ${learner_test_libs})
optionher_test(option_critic_learner_test
  SOURCES rollout_test.cc learner_test.cc policy_probe_test.cc testing/toy_push_env.cc
  LINK ${learner_test_libs})
