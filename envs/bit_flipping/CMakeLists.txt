optionher_plugin(ENV SOURCES bit_flipping.cc)
optionher_test(bit_flipping_test SOURCES bit_flipping_test.cc LINK optionher_core optionher_envs)
