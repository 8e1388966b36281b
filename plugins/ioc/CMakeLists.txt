optionher_plugin(TORCH SOURCES ioc.cc option_datasets.cc)
optionher_test(ioc_test
  SOURCES ioc_test.cc option_datasets_test.cc ../option_critic/testing/toy_push_env.cc
  LINK optionher_core optionher_plugins optionher_learners)
