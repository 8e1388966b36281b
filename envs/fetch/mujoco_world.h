// One episode of the "mujoco" engine: an mjData of a MujocoFetchModel, stepped exactly as
// Gymnasium-Robotics' v4 Fetch envs step theirs (FETCH_ENVS.md §1.2–1.10 of the reference notes):
//   - PickAndPlace's finger actuators get ctrl = current finger opening + a[3], within ctrlrange;
//   - the mocap is put on the gripper body's current pose, moved by the displacement, and its
//     quaternion has (1, 0, 1, 0) added (MuJoCo normalises it: "gripper pointing down");
//   - 20 mj_steps of 2 ms; the weld drags the arm along;
//   - blocked grippers (Reach, Push, Slide) get both finger qpos forced to 0, then mj_forward.
// Read-outs are those of the reference's observation: site positions and matrices as MuJoCo left
// them, linear and angular site velocities as site Jacobian × qvel, finger qpos and qvel.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "envs/fetch/fetch_physics.h"
#include "envs/fetch/mujoco_model.h"

namespace optionher::fetch {

class MujocoWorld : public FetchPhysics {
 public:
  // An mjData for `model` and what to do with it when the episode ends (the engine keeps a spare).
  using Data = std::unique_ptr<mjData_, std::function<void(mjData_*)>>;

  // Resets `data` to the set-up state with the object at `object_xy` (MujocoFetchModel::ResetEpisode).
  MujocoWorld(const MujocoFetchModel& model, Data data, const std::array<double, 2>& object_xy);

  void Step(const Vec3& displacement, double finger_opening_change) override;

  Vec3 GripSitePosition() const override;
  Vec3 GripSiteVelocity() const override;
  std::array<double, 2> FingerPositions() const override;
  std::array<double, 2> FingerVelocities() const override;

  bool has_object() const override { return model_.has_object(); }
  Vec3 ObjectPosition() const override;
  Vec3 ObjectVelocity() const override;
  Vec3 ObjectAngularVelocity() const override;
  std::array<double, 9> ObjectRotation() const override;

 private:
  Vec3 SitePosition(int site) const;
  // World-frame linear (`linear`) or angular velocity of a site: its Jacobian times qvel.
  Vec3 SiteVelocity(int site, bool linear) const;

  const MujocoFetchModel& model_;
  Data data_;
  mutable std::vector<double> jacobian_;  // 3 × nv scratch for SiteVelocity
};

}  // namespace optionher::fetch
