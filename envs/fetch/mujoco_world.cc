#include "envs/fetch/mujoco_world.h"

#include <algorithm>

#include <mujoco/mujoco.h>

#include "envs/fetch/fetch_settings.h"

namespace optionher::fetch {

namespace {

// Added to the gripper's quaternion every step (fetch_env.py's rot_ctrl).
constexpr double kRotationIncrement[4] = {1.0, 0.0, 1.0, 0.0};

}  // namespace

MujocoWorld::MujocoWorld(const MujocoFetchModel& model, Data data, const std::array<double, 2>& object_xy)
    : model_(model), data_(std::move(data)), jacobian_(3 * static_cast<size_t>(model.model()->nv)) {
  model_.ResetEpisode(data_.get(), object_xy);
}

void MujocoWorld::Step(const Vec3& displacement, double finger_opening_change) {
  const mjModel* m = model_.model();
  mjData* d = data_.get();
  const MujocoIds& ids = model_.ids();

  // ctrl_set_action: a position actuator's target is relative to its joint's current position.
  const double change = model_.block_gripper() ? 0.0 : finger_opening_change;
  for (int i = 0; i < m->nu; ++i) {
    double ctrl = change;
    if (m->actuator_biastype[i] != mjBIAS_NONE) ctrl += d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * i]]];
    if (m->actuator_ctrllimited[i]) ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * i], m->actuator_ctrlrange[2 * i + 1]);
    d->ctrl[i] = ctrl;
  }

  // mocap_set_action: the target starts at the gripper body's pose, so targets never accumulate.
  for (int k = 0; k < 3; ++k) d->mocap_pos[3 * ids.mocap + k] = d->xpos[3 * ids.gripper_body + k] + displacement[k];
  for (int k = 0; k < 4; ++k) {
    d->mocap_quat[4 * ids.mocap + k] = d->xquat[4 * ids.gripper_body + k] + kRotationIncrement[k];
  }

  for (int i = 0; i < kMujocoSubsteps; ++i) mj_step(m, d);

  // _step_callback: a blocked gripper's fingers are put back to closed (their qvel is kept).
  if (model_.block_gripper()) {
    d->qpos[ids.r_finger_qpos] = 0.0;
    d->qpos[ids.l_finger_qpos] = 0.0;
    mj_forward(m, d);
  }
}

Vec3 MujocoWorld::SitePosition(int site) const {
  const double* p = data_->site_xpos + 3 * site;
  return {p[0], p[1], p[2]};
}

Vec3 MujocoWorld::SiteVelocity(int site, bool linear) const {
  const mjModel* m = model_.model();
  const mjData* d = data_.get();
  mj_jacSite(m, d, linear ? jacobian_.data() : nullptr, linear ? nullptr : jacobian_.data(), site);
  Vec3 v{};
  for (int row = 0; row < 3; ++row) {
    const double* j = jacobian_.data() + row * m->nv;
    double sum = 0.0;
    for (int dof = 0; dof < m->nv; ++dof) sum += j[dof] * d->qvel[dof];
    v[row] = sum;
  }
  return v;
}

Vec3 MujocoWorld::GripSitePosition() const { return SitePosition(model_.ids().grip_site); }
Vec3 MujocoWorld::GripSiteVelocity() const { return SiteVelocity(model_.ids().grip_site, true); }

std::array<double, 2> MujocoWorld::FingerPositions() const {
  return {data_->qpos[model_.ids().r_finger_qpos], data_->qpos[model_.ids().l_finger_qpos]};
}

std::array<double, 2> MujocoWorld::FingerVelocities() const {
  return {data_->qvel[model_.ids().r_finger_dof], data_->qvel[model_.ids().l_finger_dof]};
}

Vec3 MujocoWorld::ObjectPosition() const { return SitePosition(model_.ids().object_site); }
Vec3 MujocoWorld::ObjectVelocity() const { return SiteVelocity(model_.ids().object_site, true); }
Vec3 MujocoWorld::ObjectAngularVelocity() const { return SiteVelocity(model_.ids().object_site, false); }

std::array<double, 9> MujocoWorld::ObjectRotation() const {
  std::array<double, 9> rotation{};
  const double* mat = data_->site_xmat + 9 * model_.ids().object_site;
  std::copy(mat, mat + 9, rotation.begin());
  return rotation;
}

}  // namespace optionher::fetch
