// What distinguishes the four Fetch tasks: the numbers of Gymnasium-Robotics' reach.py, push.py,
// slide.py and pick_and_place.py (v4), plus the scene each one is played in. The shared core
// (world, drive, observation, sampling) reads only this struct; each plugin folder fills one in.
#pragma once

#include <array>
#include <string>

#include "envs/fetch/vec3.h"

namespace optionher::fetch {

enum class FetchObject { kNone, kBlock, kPuck };

struct TableSpec {
  Vec3 centre;
  Vec3 half_extents;
  double friction = 1.0;           // sliding friction (Slide's table: 0.1)
  double spinning_friction = 0.005;  // MuJoCo's default torsional coefficient
};

// How the "mujoco" engine sets the task up in Gymnasium-Robotics' model (the task's XML file and
// the initial_qpos / gripper_extra_height of its reach.py, push.py, slide.py, pick_and_place.py).
struct MujocoTaskModel {
  std::string file;                    // under <model_dir>/fetch/
  double base_slide = 0.405;           // initial qpos of robot0:slide0 (slide1 0.48, slide2 0)
  double gripper_extra_height = 0.0;   // raises the set-up mocap target
  Vec3 object_start{};                 // initial qpos of object0:joint, identity orientation
};

struct FetchTask {
  std::string name;  // registry name, e.g. "FetchPush"
  FetchObject object = FetchObject::kNone;
  // Reach, Push and Slide keep the fingers shut and ignore action[3].
  bool block_gripper = true;
  // Grip site at the start of every episode (the reference's settled post-setup position).
  Vec3 initial_grip{};
  // World x of the robot's base_link, which places the shoulder and therefore the reach limit.
  double robot_base_x = 0.0;
  TableSpec table;
  double object_friction = 1.0;
  // Height of the object's centre when it rests on the table; object goals sit at this height.
  double object_rest_z = 0.0;
  double obj_range = 0.0;     // object xy ~ initial grip xy + U(-obj_range, obj_range)²
  double target_range = 0.0;  // goal ~ initial grip + U(-target_range, target_range)³ + offset
  Vec3 target_offset{};
  bool target_in_the_air = false;  // half of the goals lifted by U(0, 0.45) (PickAndPlace)
  // The paper's constant object start for `object_placement: fixed`.
  std::array<double, 2> fixed_object_xy{};
  double paper_success_threshold = 0.07;
  double object_moved_tolerance = 1e-4;
  MujocoTaskModel mujoco;
};

inline bool HasObject(const FetchTask& task) { return task.object != FetchObject::kNone; }

}  // namespace optionher::fetch
