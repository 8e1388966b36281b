// Holds a multibody's base at a fixed world orientation (the angular half of a fixed
// constraint): the gripper keeps pointing down while its position is left to the weld drive.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>

namespace optionher::fetch {

class OrientationHold : public btMultiBodyFixedConstraint {
 public:
  // `world_rotation`: the base orientation to hold; the applied torque impulse per row is capped
  // with setMaxAppliedImpulse as for any multibody constraint.
  OrientationHold(btMultiBody* body, const btMatrix3x3& world_rotation);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
};

}  // namespace optionher::fetch
