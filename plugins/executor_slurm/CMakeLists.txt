optionher_plugin(SOURCES captured_command.cc slurm_queue.cc sbatch_script.cc slurm_executor.cc)
optionher_test(executor_slurm_tests SOURCES sbatch_script_test.cc slurm_queue_test.cc
               LINK optionher_core optionher_plugins)
