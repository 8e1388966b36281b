optionher_plugin(SOURCES random_policy.cc)
