optionher_plugin(TORCH SOURCES moc.cc occupancy.cc)
optionher_test(moc_test
  SOURCES moc_test.cc ../option_critic/testing/toy_push_env.cc
  LINK optionher_core optionher_conformance optionher_plugins optionher_learners)
# Training runs on FetchReach and BitFlipping: a few minutes on one core.
if(TARGET optionher_envs)
  optionher_test(moc_learning_test
    SOURCES moc_learning_test.cc
    LINK optionher_core optionher_envs optionher_plugins optionher_learners
    LABELS learning TIMEOUT 1800)
endif()
