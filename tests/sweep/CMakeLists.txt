# End-to-end sweeps through the binary: the local executor, and a real single-node Slurm cluster
# (scripts/slurm_test_cluster; label "slurm", skipped where slurm-wlm and munge are missing).
optionher_test(sweep_cli_tests SOURCES sweep_cli_test.cc LINK optionher_core TIMEOUT 300)
add_dependencies(sweep_cli_tests optionher)
optionher_uses_test_binary(sweep_cli_tests)
optionher_test(slurm_cluster_tests SOURCES slurm_cluster_test.cc LINK optionher_core LABELS slurm TIMEOUT 240)
add_dependencies(slurm_cluster_tests optionher)
