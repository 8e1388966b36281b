optionher_plugin(SOURCES shell_words.cc sweep_plan.cc sweep_lock.cc sweep_results.cc cmd_sweep.cc)
optionher_test(sweep_unit_tests
  SOURCES shell_words_test.cc sweep_plan_test.cc sweep_results_test.cc
  LINK optionher_core optionher_envs optionher_plugins)
