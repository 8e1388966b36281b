optionher_plugin(ENV SOURCES fetch_reach.cc)
optionher_test(fetch_reach_test SOURCES fetch_reach_test.cc LINK optionher_core optionher_envs)
