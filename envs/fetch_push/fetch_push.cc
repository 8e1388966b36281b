#include "envs/fetch_push/fetch_push.h"

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

FetchTask FetchPushTask() {
  FetchTask task;
  task.name = "FetchPush";
  task.object = FetchObject::kBlock;
  task.block_gripper = true;
  // The reference starts with the fingertips pressed 5 mm into the table; here they just touch it.
  task.initial_grip = {1.34821, 0.74895, 0.4185};
  task.robot_base_x = 0.2869 + 0.405;
  task.table = {{1.3, 0.75, 0.2}, {0.25, 0.35, 0.2}, 1.0, 0.005};
  task.object_friction = 1.0;
  task.object_rest_z = 0.425;
  task.obj_range = 0.15;
  task.target_range = 0.15;
  task.fixed_object_xy = {1.21251978, 0.69473044};
  task.paper_success_threshold = 0.07;
  task.object_moved_tolerance = 1e-4;
  task.mujoco = {"push.xml", 0.405, 0.0, {1.25, 0.53, 0.4}};
  return task;
}

OPTIONHER_REGISTER(GoalEnv, FetchPluginInfo(FetchPushTask(), "Fetch: push a block to a goal on the table (Bullet or MuJoCo)"),
                   FetchFactory(&FetchPushTask));

}  // namespace optionher::fetch
