optionher_plugin(SOURCES her.cc)
optionher_test(her_test SOURCES her_test.cc LINK optionher_core optionher_envs optionher_plugins)
