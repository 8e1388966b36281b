// MuJoCo's joint damping of a free body, for Bullet rigid bodies. The reference model gives its
// object's free joint damping="0.01": a torque (force) of −0.01 × the angular (linear) velocity on
// each degree of freedom. Bullet's own damping is one isotropic fraction per second for all
// rotations, so it cannot give a puck, whose inertia differs between its axis and its diameters,
// the reference's decay.
#pragma once

class btRigidBody;

namespace optionher::fetch {

// One physics step `dt` of that damping (`damping` in N·s/m and N·m·s/rad): each degree of
// freedom's velocity falls by exp(−damping · dt / its mass or principal inertia), the rotations
// about the body's own principal axes as MuJoCo damps them.
void DampFreeJoint(btRigidBody& body, double damping, double dt);

}  // namespace optionher::fetch
