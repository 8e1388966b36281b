#include "envs/fetch/weld_drive.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace optionher::fetch {

btVector3 WeldForce(const WeldDriveSpec& spec, double mass, const btVector3& target, const btVector3& position,
                    const btVector3& velocity) {
  const double d = spec.impedance;
  const double stiffness = 1.0 / (d * d * spec.time_constant * spec.time_constant * spec.damping_ratio *
                                  spec.damping_ratio);
  const double damping = 2.0 / (d * spec.time_constant);
  const btVector3 reference_acceleration = (target - position) * static_cast<btScalar>(stiffness) -
                                           velocity * static_cast<btScalar>(damping);
  const btVector3 carried_weight(0, 0, static_cast<btScalar>(spec.gravity));
  const btVector3 acceleration = (reference_acceleration + carried_weight) * static_cast<btScalar>(d) -
                                 velocity * static_cast<btScalar>(spec.arm_drag);
  return acceleration * static_cast<btScalar>(mass);
}

double TotalMass(const btMultiBody& body) {
  double mass = body.getBaseMass();
  for (int i = 0; i < body.getNumLinks(); ++i) mass += body.getLinkMass(i);
  return mass;
}

}  // namespace optionher::fetch
