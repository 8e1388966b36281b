optionher_test(cli_tests SOURCES cli_test.cc plugin_listing_test.cc experiments_test.cc reliability_test.cc
               pinned_metrics_test.cc
               LINK optionher_core)
add_dependencies(cli_tests optionher)
optionher_uses_test_binary(cli_tests)
