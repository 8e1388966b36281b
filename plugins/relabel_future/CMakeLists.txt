optionher_plugin(SOURCES future.cc)
optionher_test(relabel_future_test SOURCES future_test.cc LINK optionher_core optionher_plugins)
