optionher_plugin(ENV SOURCES fetch_push.cc)
optionher_test(fetch_push_test SOURCES fetch_push_test.cc LINK optionher_core optionher_envs)
