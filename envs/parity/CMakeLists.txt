# `optionher parity`: the parity probes (one file per family of statistics), the table and its
# tolerances, and the command. Engine-agnostic: the probes read observations through GoalEnv.
optionher_plugin(ENV SOURCES
  finger_probe.cc
  observation_fields.cc
  parity_command.cc
  parity_suite.cc
  parity_table.cc
  pressing_probe.cc
  probe.cc
  push_probe.cc
  random_policy_probe.cc
  sample_stats.cc
  slide_strike_probe.cc
  velocity_probe.cc
  workspace_probe.cc)

optionher_test(parity_test
  SOURCES parity_table_test.cc probes_test.cc sample_stats_test.cc parity_bullet_test.cc
  LINK optionher_core optionher_envs)
# parity_bullet_test runs `optionher parity`.
add_dependencies(parity_test optionher)

# The MuJoCo-against-Bullet tables of the four tasks (skipped without the model files).
optionher_test(parity_engines_test SOURCES parity_engines_test.cc LINK optionher_core optionher_envs
               LABELS parity TIMEOUT 300)
