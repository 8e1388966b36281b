// Contact-coefficient mixing as MuJoCo does it.
//
// Bullet multiplies the two bodies' friction coefficients; MuJoCo takes the larger one. With the
// product, Slide's 0.1 puck on the 0.1 table would slide on 0.01. These callbacks are process-wide
// Bullet globals; every env in the project uses the same rule, so installing them is idempotent.
#pragma once

namespace optionher::fetch {

// Sliding and torsional friction: max of the two bodies; rolling friction: none.
void InstallMaxFrictionRule();

}  // namespace optionher::fetch
