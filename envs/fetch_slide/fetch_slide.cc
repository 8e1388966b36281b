#include "envs/fetch_slide/fetch_slide.h"

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

FetchTask FetchSlideTask() {
  FetchTask task;
  task.name = "FetchSlide";
  task.object = FetchObject::kPuck;
  task.block_gripper = true;
  task.initial_grip = {0.99612, 0.74891, 0.4185};  // fingertips touching the table
  task.robot_base_x = 0.2869 + 0.05;              // the robot stands 35.5 cm further back
  task.table = {{1.32441906, 0.75018422, 0.2}, {0.625, 0.45, 0.2}, 0.1, 0.005};
  task.object_friction = 0.1;
  task.object_rest_z = 0.42;
  task.obj_range = 0.1;
  task.target_range = 0.3;
  task.target_offset = {0.4, 0.0, 0.0};
  task.fixed_object_xy = {1.08673492, 0.67469755};
  task.paper_success_threshold = 0.2;
  // A puck on 0.1 friction creeps after contact; smaller motions do not count as moving it.
  task.object_moved_tolerance = 5e-3;
  task.mujoco = {"slide.xml", 0.05, -0.02, {1.7, 1.1, 0.41}};
  return task;
}

OPTIONHER_REGISTER(GoalEnv,
                   FetchPluginInfo(FetchSlideTask(), "Fetch: slide a puck to a goal on a low-friction table (Bullet or MuJoCo)"),
                   FetchFactory(&FetchSlideTask));

}  // namespace optionher::fetch
