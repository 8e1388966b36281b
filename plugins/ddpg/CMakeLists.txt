# The `ddpg` learner: DDPG + HER on LibTorch modules and autograd (docs/DDPG_HER.md).
optionher_plugin(TORCH SOURCES
  ddpg_config.cc
  clipped_normaliser.cc
  episode_replay.cc
  networks.cc
  losses.cc
  ddpg.cc
  ddpg_checkpoint.cc)

set(ddpg_test_libs optionher_core optionher_plugins optionher_learners)
optionher_test(ddpg_test
  SOURCES clipped_normaliser_test.cc episode_replay_test.cc losses_test.cc ddpg_test.cc
          ../option_critic/testing/toy_push_env.cc
  LINK ${ddpg_test_libs})
# DDPG with and without HER on BitFlipping: a couple of minutes on one core.
if(TARGET optionher_envs)
  optionher_test(ddpg_learning_test
    SOURCES ddpg_learning_test.cc
    LINK optionher_core optionher_envs optionher_plugins optionher_learners
    LABELS learning TIMEOUT 1800)
endif()
