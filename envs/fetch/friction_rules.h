// Contact-coefficient mixing as MuJoCo does it.
//
// Bullet multiplies the two bodies' friction coefficients; MuJoCo takes the larger one. With the
// product, Slide's 0.1 puck on the 0.1 table would slide on 0.01. These callbacks are process-wide
// Bullet globals; every env in the project uses the same rule, so installing them is idempotent.
#pragma once

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace optionher::fetch {

// Sliding friction: max of the two bodies. Between two rigid bodies (object–table, object–floor):
// no torsional friction, as MuJoCo's condim-3 contacts have none, and the larger rolling
// friction of the two (docs/ENVS.md, "Object–table friction"). Contacts of the gripper (a
// multibody): the larger torsional friction (MuJoCo's condim 4) and no rolling friction.
void InstallMaxFrictionRule();

// Gives `body`'s contacts with other rigid bodies (the table) MuJoCo's pyramidal friction cone
// instead of Bullet's isotropic friction. MuJoCo's pyramid, edges along the table's axes, allows
// μ·N along an axis and μ·N/√2 along a diagonal; here each contact gets two friction directions
// along the diagonals, each clamped to μ·N/√2, which bounds the same square.
void UsePyramidalFriction(btDiscreteDynamicsWorld& world, btRigidBody* body);

}  // namespace optionher::fetch
