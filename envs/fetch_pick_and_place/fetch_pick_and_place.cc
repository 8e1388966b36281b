#include "envs/fetch_pick_and_place/fetch_pick_and_place.h"

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

FetchTask FetchPickAndPlaceTask() {
  FetchTask task;
  task.name = "FetchPickAndPlace";
  task.object = FetchObject::kBlock;
  task.block_gripper = false;
  task.initial_grip = {1.34196, 0.74910, 0.53471};
  task.robot_base_x = 0.2869 + 0.405;
  task.table = {{1.3, 0.75, 0.2}, {0.25, 0.35, 0.2}, 1.0, 0.005};
  task.object_friction = 1.0;
  task.object_rest_z = 0.425;
  task.obj_range = 0.15;
  task.target_range = 0.15;
  task.target_in_the_air = true;
  task.fixed_object_xy = {1.21251978, 0.69473044};
  task.paper_success_threshold = 0.07;
  task.object_moved_tolerance = 1e-4;
  task.mujoco = {"pick_and_place.xml", 0.405, 0.2, {1.25, 0.53, 0.4}};
  return task;
}

OPTIONHER_REGISTER(GoalEnv,
                   FetchPluginInfo(FetchPickAndPlaceTask(), "Fetch: pick up a block and place it at a goal (Bullet or MuJoCo)"),
                   FetchFactory(&FetchPickAndPlaceTask));

}  // namespace optionher::fetch
