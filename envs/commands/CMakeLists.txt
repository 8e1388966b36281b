# Commands that work on any registered env.
optionher_plugin(ENV SOURCES bench_env_command.cc params_option.cc)

optionher_test(bench_env_command_test SOURCES bench_env_command_test.cc LINK optionher_core)
add_dependencies(bench_env_command_test optionher)
