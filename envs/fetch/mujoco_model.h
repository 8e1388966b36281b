// Gymnasium-Robotics' Fetch model for one task, loaded once per env and set up as the reference's
// _env_setup does; every episode of the "mujoco" engine starts from the state saved after it.
//
// Loading a model parses the XML and the arm's meshes (tens of milliseconds), so it happens once
// per env; an episode only resets an mjData (MujocoWorld).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/fetch_task.h"

// MuJoCo's own types, declared here so only the backend's .cc files include <mujoco/mujoco.h>.
struct mjModel_;
struct mjData_;

namespace optionher::fetch {

// Indices into the model's arrays of the elements the task reads and drives.
struct MujocoIds {
  int grip_site = -1;      // robot0:grip
  int gripper_body = -1;   // robot0:gripper_link, which the mocap weld drags
  int mocap = -1;          // mocap index of robot0:mocap
  int r_finger_qpos = -1;  // robot0:r_gripper_finger_joint
  int l_finger_qpos = -1;  // robot0:l_gripper_finger_joint
  int r_finger_dof = -1;
  int l_finger_dof = -1;
  int object_site = -1;    // object0 (tasks with an object)
  int object_qpos = -1;    // object0:joint
};

class MujocoFetchModel {
 public:
  // Loads <model_dir>/fetch/<task.mujoco.file> and runs the set-up: the task's initial qpos, the
  // weld reset, the mocap at the start target, 10 control periods of settling. Throws UserError
  // (naming the variable or parameter to set, and quoting MuJoCo's error) when the directory or
  // the model is missing or unusable. Before the set-up, the settings' object_contact_timeconst
  // (> 0) replaces the time constant of the object's contacts, and object_joint_damping the
  // damping of its free joint.
  MujocoFetchModel(const FetchTask& task, const FetchSettings& settings);
  ~MujocoFetchModel();
  MujocoFetchModel(const MujocoFetchModel&) = delete;
  MujocoFetchModel& operator=(const MujocoFetchModel&) = delete;

  const mjModel_* model() const { return model_; }
  const MujocoIds& ids() const { return ids_; }
  bool block_gripper() const { return block_gripper_; }
  bool has_object() const { return ids_.object_site >= 0; }
  // The grip site and object site after the set-up (the reference's initial_gripper_xpos and
  // height_offset's point).
  const std::array<double, 3>& setup_grip() const { return setup_grip_; }
  const std::array<double, 3>& setup_object() const { return setup_object_; }

  // The reference's _reset_sim (v4): mj_resetData, then the saved time, qpos, qvel and act, then
  // the object's x and y (its z and orientation keep their settled values), then mj_forward.
  void ResetEpisode(mjData_* data, const std::array<double, 2>& object_xy) const;

 private:
  mjModel_* model_ = nullptr;
  MujocoIds ids_;
  bool block_gripper_ = true;
  double setup_time_ = 0.0;
  std::vector<double> setup_qpos_, setup_qvel_, setup_act_;
  std::array<double, 3> setup_grip_{}, setup_object_{};
};

}  // namespace optionher::fetch
