// Random object starts and goals, as the reference's _reset_sim and _sample_goal draw them, from
// the project's bit-portable Rng (the draw order matches the reference: 2 per object try, then 3
// for the goal, then the in-the-air coin and height where the task has them).
#pragma once

#include <array>

#include "core/rng.h"
#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

// The reference keeps the object at least this far (xy) from the gripper's start.
inline constexpr double kMinObjectGripperDistance = 0.1;

// Object xy: initial grip xy + U(-obj_range, obj_range)², redrawn while closer than 0.1 m.
std::array<double, 2> SampleObjectXY(Rng& rng, const FetchTask& task);

// Reach: initial grip + U(-r, r)³. Object tasks: the same plus target_offset, at the object's rest
// height, lifted by U(0, 0.45) half of the time when the target may be in the air.
Vec3 SampleGoal(Rng& rng, const FetchTask& task);

}  // namespace optionher::fetch
