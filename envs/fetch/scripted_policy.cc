#include "envs/fetch/scripted_policy.h"

#include <algorithm>

#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/observation.h"

namespace optionher::fetch {

ObsView::ObsView(const GoalObs& obs) {
  const auto& o = obs.observation;
  const auto slice = [&o](int at) { return Vec3{o[at], o[at + 1], o[at + 2]}; };
  grip = slice(kGripPosOffset);
  goal = {obs.desired_goal[0], obs.desired_goal[1], obs.desired_goal[2]};
  const double dt = geometry::kControlPeriod;
  if (o.size() == static_cast<size_t>(kObservationSizeWithObject)) {
    object = slice(kObjectPosOffset);
    fingers = {o[9], o[10]};
    grip_velocity = Scale(slice(20), 1.0 / dt);
    object_velocity = Add(Scale(slice(14), 1.0 / dt), grip_velocity);
  } else {
    fingers = {o[3], o[4]};
    grip_velocity = Scale(slice(5), 1.0 / dt);
  }
}

std::array<double, 3> MoveBy(const Vec3& delta) {
  std::array<double, 3> a{};
  for (int i = 0; i < 3; ++i) a[i] = std::clamp(delta[i] / kTravelPerFullAction, -1.0, 1.0);
  return a;
}

double SegmentDistanceXY(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab{b[0] - a[0], b[1] - a[1], 0.0};
  const Vec3 ap{p[0] - a[0], p[1] - a[1], 0.0};
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(Dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return NormXY(Sub(ap, Scale(ab, t)));
}

std::unique_ptr<ScriptedPolicy> MakeScriptedPolicy(const FetchTask& task) {
  switch (task.object) {
    case FetchObject::kNone: return MakeReachScript();
    case FetchObject::kPuck: return MakeSlideScript();
    case FetchObject::kBlock: return task.block_gripper ? MakePushScript() : MakePickAndPlaceScript();
  }
  return nullptr;
}

}  // namespace optionher::fetch
