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
  LINK optionher_core)
