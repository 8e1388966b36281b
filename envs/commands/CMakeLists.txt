# Commands that work on any registered env.
target_sources(optionher_envs PRIVATE bench_env_command.cc params_option.cc)
