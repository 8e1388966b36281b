optionher_plugin(ENV SOURCES fetch_slide.cc)
optionher_test(fetch_slide_test SOURCES fetch_slide_test.cc LINK optionher_core optionher_envs)
