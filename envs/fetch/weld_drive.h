// The drive that moves the floating gripper: the counterpart of the reference's mocap weld.
//
// The reference welds a mocap body to the gripper with solref (0.02, 1) and solimp (0.9, 0.95,
// 0.001): a soft constraint that asks for the reference acceleration  a_ref = k·e − b·v  of the
// position error e (target − gripper) and velocity v, with k = 1/(d²·τ²·ζ²) and b = 2/(d·τ)
// (τ = 0.02 s, ζ = 1, impedance d = 0.95 beyond 1 mm of error), and obtains the fraction d of it:
// the gripper's acceleration is  d·a_ref + (1−d)·a_free,  where a_free is what gravity and the
// arm's own dynamics would give it alone. That has three visible consequences, all reproduced
// here by applying this acceleration as a force on the gripper's mass at every substep:
// - a step target is approached along a critically damped curve with a 20 ms time constant, so
//   at the end of a 40 ms control step the gripper is still moving but decelerating (its velocity
//   is about 0.7× the step's mean velocity, as the reference's observation shows);
// - a (1−d) share of the weight is not carried: the gripper sinks 0.1–0.2 mm per step at a = 0;
// - the force grows with the error like a spring, so pressing on the table gives a normal force
//   that grows with the commanded depth, not a fixed cap.
// The arm's joint damping and inertia are represented by a linear drag on the gripper's velocity,
// calibrated so that a full action moves the gripper 0.031–0.032 m per step once moving, as on the
// reference (its first steps from rest: 0.0295, 0.0321, 0.0314).
#pragma once

#include <LinearMath/btVector3.h>

class btMultiBody;

namespace optionher::fetch {

struct WeldDriveSpec {
  double time_constant = 0.02;  // solref[0]
  double damping_ratio = 1.0;   // solref[1]
  double impedance = 0.95;      // solimp[1]: the share of the reference acceleration obtained
  double arm_drag = 15.0;       // 1/s: the arm's damping, as a deceleration per unit velocity
  double gravity = 9.81;
};

// Force on the gripper's base that produces the weld's acceleration for a gripper (all its links,
// mass `mass`) at `position` moving at `velocity`, towards `target`. Gravity acts separately, so
// the force carries the share d of the weight.
btVector3 WeldForce(const WeldDriveSpec& spec, double mass, const btVector3& target, const btVector3& position,
                    const btVector3& velocity);

// Total mass of a multibody (base and links).
double TotalMass(const btMultiBody& body);

}  // namespace optionher::fetch
