target_sources(optionher_envs PRIVATE fetch_push.cc)
optionher_test(fetch_push_test SOURCES fetch_push_test.cc LINK optionher_core optionher_envs)
