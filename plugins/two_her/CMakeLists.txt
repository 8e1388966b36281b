optionher_plugin(SOURCES two_her.cc)
optionher_test(two_her_test SOURCES two_her_test.cc LINK optionher_core optionher_plugins)
