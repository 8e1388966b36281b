#include "envs/fetch/observation.h"

#include "envs/fetch/euler.h"
#include "envs/fetch/fetch_geometry.h"

namespace optionher::fetch {

std::vector<double> BuildObservation(const FetchPhysics& world) {
  const double dt = geometry::kControlPeriod;
  const Vec3 grip = world.GripSitePosition();
  const Vec3 grip_vel = Scale(world.GripSiteVelocity(), dt);
  const auto fingers = world.FingerPositions();
  const auto finger_vel = world.FingerVelocities();

  std::vector<double> obs;
  obs.reserve(world.has_object() ? kObservationSizeWithObject : kObservationSizeWithoutObject);
  const auto append = [&obs](const auto& values) { obs.insert(obs.end(), values.begin(), values.end()); };
  append(grip);
  if (world.has_object()) {
    const Vec3 object = world.ObjectPosition();
    append(object);
    append(Sub(object, grip));
    append(fingers);
    append(MatToEuler(world.ObjectRotation()));
    append(Sub(Scale(world.ObjectVelocity(), dt), grip_vel));
    append(Scale(world.ObjectAngularVelocity(), dt));
  } else {
    append(fingers);
  }
  append(grip_vel);
  append(std::array<double, 2>{finger_vel[0] * dt, finger_vel[1] * dt});
  return obs;
}

}  // namespace optionher::fetch
