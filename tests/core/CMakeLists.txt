optionher_test(core_tests
  SOURCES
    test_plugins.cc
    suggest_test.cc
    params_test.cc
    registry_test.cc
    rng_test.cc
    manifest_test.cc
    manifest_errors_test.cc
    atomic_file_test.cc
    runner_test.cc
    json_text_test.cc
    manifest_mutation_test.cc
    run_folder_test.cc
    folder_lock_test.cc
    divergence_test.cc
    ../support/diverging_learner.cc
  LINK optionher_core)
