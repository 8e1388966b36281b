#include "envs/fetch/mujoco_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "core/errors.h"
#include "envs/fetch/fetch_settings.h"

namespace optionher::fetch {

namespace {

// _env_setup puts the mocap here relative to the grip site at qpos0, pointing the gripper down.
constexpr std::array<double, 3> kSetupTargetOffset{-0.498, 0.005, -0.431};
constexpr std::array<double, 4> kGripperDown{1.0, 0.0, 1.0, 0.0};
constexpr int kSetupPeriods = 10;
constexpr double kObjectSolmix = 1e6;

std::string WhatToSet() {
  return fmt::format("set {} or env.model_dir to the gymnasium_robotics/envs/assets directory of an installed "
                     "gymnasium-robotics (the one holding fetch/push.xml)",
                     kFetchAssetsVariable);
}

struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};

}  // namespace

MujocoFetchModel::MujocoFetchModel(const FetchTask& task, const FetchSettings& settings)
    : block_gripper_(task.block_gripper) {
  namespace fs = std::filesystem;
  const std::string& model_dir = settings.model_dir;
  if (model_dir.empty()) {
    throw UserError(fmt::format("{}: engine 'mujoco' needs Gymnasium-Robotics' Fetch model files, but model_dir is "
                                "empty: {}",
                                task.name, WhatToSet()));
  }
  const fs::path file = fs::path(model_dir) / "fetch" / task.mujoco.file;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw UserError(fmt::format("{}: engine 'mujoco': no model file {} (model_dir '{}'): {}", task.name,
                                file.string(), model_dir, WhatToSet()));
  }
  char error[1000] = "";
  model_ = mj_loadXML(file.string().c_str(), nullptr, error, sizeof error);
  if (!model_) {
    throw UserError(fmt::format("{}: engine 'mujoco': MuJoCo cannot load {}: {}. {}", task.name, file.string(),
                                error[0] ? error : "unknown error", WhatToSet()));
  }
  try {
    const mjModel* m = model_;
    const auto find = [&](int type, const char* name) {
      const int id = mj_name2id(m, type, name);
      if (id < 0) {
        throw UserError(fmt::format("{}: engine 'mujoco': {} has no element '{}'; it is not Gymnasium-Robotics' "
                                    "Fetch model. {}",
                                    task.name, file.string(), name, WhatToSet()));
      }
      return id;
    };
    if (std::fabs(m->opt.timestep - kMujocoTimestep) > 1e-12) {
      throw UserError(fmt::format("{}: engine 'mujoco': {} has timestep {} s, the Fetch model's is {} s", task.name,
                                  file.string(), m->opt.timestep, kMujocoTimestep));
    }
    ids_.grip_site = find(mjOBJ_SITE, "robot0:grip");
    ids_.gripper_body = find(mjOBJ_BODY, "robot0:gripper_link");
    ids_.mocap = m->body_mocapid[find(mjOBJ_BODY, "robot0:mocap")];
    const int r_finger = find(mjOBJ_JOINT, "robot0:r_gripper_finger_joint");
    const int l_finger = find(mjOBJ_JOINT, "robot0:l_gripper_finger_joint");
    ids_.r_finger_qpos = m->jnt_qposadr[r_finger];
    ids_.l_finger_qpos = m->jnt_qposadr[l_finger];
    ids_.r_finger_dof = m->jnt_dofadr[r_finger];
    ids_.l_finger_dof = m->jnt_dofadr[l_finger];
    if (HasObject(task)) {
      ids_.object_site = find(mjOBJ_SITE, "object0");
      const int object_joint = find(mjOBJ_JOINT, "object0:joint");
      ids_.object_qpos = m->jnt_qposadr[object_joint];
      for (int dof = 0; dof < 6; ++dof) model_->dof_damping[m->jnt_dofadr[object_joint] + dof] = settings.object_joint_damping;
      if (settings.object_contact_timeconst > 0) {
        // A contact mixes its two geoms' solref in proportion to their solmix; an overwhelming
        // solmix makes the object's own value the one of every contact it is in.
        const int geom = find(mjOBJ_GEOM, "object0");
        model_->geom_solref[mjNREF * geom] = settings.object_contact_timeconst;
        model_->geom_solmix[geom] = kObjectSolmix;
      }
    }
    if (ids_.mocap < 0) throw UserError(task.name + ": engine 'mujoco': robot0:mocap is not a mocap body");

    // reset_mocap_welds writes the first 7 numbers of every weld's data, as the reference does.
    for (int i = 0; i < m->neq; ++i) {
      if (m->eq_type[i] != mjEQ_WELD) continue;
      const double relpose[7] = {0, 0, 0, 0, 0, 0, 1};
      std::copy(relpose, relpose + 7, model_->eq_data + i * mjNEQDATA);
    }

    // _env_setup: named initial qpos, weld reset (with its mj_forward), mj_forward, the mocap at
    // the start target, 10 control periods; then the state every episode starts from.
    std::unique_ptr<mjData, DataDeleter> owned(mj_makeData(m));
    mjData* d = owned.get();
    if (!d) throw UserError(task.name + ": engine 'mujoco': MuJoCo could not allocate the simulation data");
    d->qpos[m->jnt_qposadr[find(mjOBJ_JOINT, "robot0:slide0")]] = task.mujoco.base_slide;
    d->qpos[m->jnt_qposadr[find(mjOBJ_JOINT, "robot0:slide1")]] = 0.48;
    d->qpos[m->jnt_qposadr[find(mjOBJ_JOINT, "robot0:slide2")]] = 0.0;
    if (HasObject(task)) {
      const double start[7] = {task.mujoco.object_start[0], task.mujoco.object_start[1], task.mujoco.object_start[2],
                               1, 0, 0, 0};
      std::copy(start, start + 7, d->qpos + ids_.object_qpos);
    }
    mj_forward(m, d);
    mj_forward(m, d);
    for (int k = 0; k < 3; ++k) {
      d->mocap_pos[3 * ids_.mocap + k] = d->site_xpos[3 * ids_.grip_site + k] + kSetupTargetOffset[k];
    }
    d->mocap_pos[3 * ids_.mocap + 2] += task.mujoco.gripper_extra_height;
    std::copy(kGripperDown.begin(), kGripperDown.end(), d->mocap_quat + 4 * ids_.mocap);
    for (int i = 0; i < kSetupPeriods * kMujocoSubsteps; ++i) mj_step(m, d);

    setup_time_ = d->time;
    setup_qpos_.assign(d->qpos, d->qpos + m->nq);
    setup_qvel_.assign(d->qvel, d->qvel + m->nv);
    setup_act_.assign(d->act, d->act + m->na);
    std::copy(d->site_xpos + 3 * ids_.grip_site, d->site_xpos + 3 * ids_.grip_site + 3, setup_grip_.begin());
    if (HasObject(task)) {
      std::copy(d->site_xpos + 3 * ids_.object_site, d->site_xpos + 3 * ids_.object_site + 3, setup_object_.begin());
    }
  } catch (...) {
    mj_deleteModel(model_);
    throw;
  }
}

MujocoFetchModel::~MujocoFetchModel() { mj_deleteModel(model_); }

void MujocoFetchModel::ResetEpisode(mjData* d, const std::array<double, 2>& object_xy) const {
  const mjModel* m = model_;
  mj_resetData(m, d);
  d->time = setup_time_;
  std::copy(setup_qpos_.begin(), setup_qpos_.end(), d->qpos);
  std::copy(setup_qvel_.begin(), setup_qvel_.end(), d->qvel);
  std::copy(setup_act_.begin(), setup_act_.end(), d->act);
  if (has_object()) {
    d->qpos[ids_.object_qpos] = object_xy[0];
    d->qpos[ids_.object_qpos + 1] = object_xy[1];
  }
  mj_forward(m, d);
}

}  // namespace optionher::fetch
