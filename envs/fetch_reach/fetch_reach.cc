#include "envs/fetch_reach/fetch_reach.h"

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

FetchTask FetchReachTask() {
  FetchTask task;
  task.name = "FetchReach";
  task.object = FetchObject::kNone;
  task.block_gripper = true;
  task.initial_grip = {1.34186, 0.74910, 0.53471};  // grip site 20 cm above the table
  task.robot_base_x = 0.2869 + 0.4049;              // reach.xml's base slide
  task.table = {{1.3, 0.75, 0.2}, {0.25, 0.35, 0.2}, 1.0, 0.005};
  task.target_range = 0.15;
  task.paper_success_threshold = 0.07;
  task.mujoco = {"reach.xml", 0.4049, 0.2, {}};
  return task;
}

OPTIONHER_REGISTER(GoalEnv, FetchPluginInfo(FetchReachTask(), "Fetch: move the gripper to a goal position (Bullet or MuJoCo)"),
                   FetchFactory(&FetchReachTask));

}  // namespace optionher::fetch
