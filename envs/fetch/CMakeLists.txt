# The Fetch core shared by the four task plugins, its two physics engines (bullet_engine.cc with
# fetch_world.cc and its parts; mujoco_*.cc, the only files that include MuJoCo), and the Fetch
# commands (oracle, rollout).
optionher_plugin(ENV SOURCES
  bullet_engine.cc
  bullet_scene.cc
  command_support.cc
  episode_sampling.cc
  euler.cc
  fetch_env.cc
  fetch_physics.cc
  fetch_settings.cc
  fetch_world.cc
  free_joint_damping.cc
  friction_rules.cc
  gripper_body.cc
  mujoco_engine.cc
  mujoco_model.cc
  mujoco_world.cc
  observation.cc
  orientation_hold.cc
  oracle_command.cc
  oracle_evaluation.cc
  pick_and_place_script.cc
  push_script.cc
  reach_clamp.cc
  reach_script.cc
  rollout.cc
  rollout_command.cc
  scripted_policy.cc
  slide_script.cc
  weld_drive.cc)

# The physics against the reference's parity statistics (test-only probe code).
optionher_test(bullet_parity_test
  SOURCES
    bullet_parity_test.cc
    parity_probe.cc
  LINK optionher_core optionher_envs)

optionher_test(fetch_core_test
  SOURCES
    determinism_test.cc
    episode_sampling_test.cc
    euler_test.cc
    fetch_env_test.cc
    fetch_settings_test.cc
    free_joint_damping_test.cc
    mujoco_world_test.cc
    reach_clamp_test.cc
  LINK optionher_core optionher_envs)
# The cross-process determinism test runs `optionher rollout` twice.
add_dependencies(fetch_core_test optionher)
