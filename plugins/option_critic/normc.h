// Column-normalised Gaussian initialisation ("normc"), as the reference initialises its layers.
//
// Values are drawn from N(0, 1) in row-major order over `shape` and every vector along axis 0 is
// rescaled to L2 norm `std`. For a Dense weight [in, out] that normalises each output unit's
// incoming weights. For a per-option head [O, in, out] axis 0 is the *option* axis, so each
// (in, out) entry's vector over the options has norm `std` and single weights are ≈ std/√O —
// the reference's behaviour. `over_option_axis = false` instead normalises each option's
// [in, out] matrix per column, as a Dense layer per option would be.
#pragma once

#include <vector>

#include "core/rng.h"

namespace optionher::oc {

void NormcInit(const std::vector<int>& shape, float std, bool over_option_axis, Rng& rng, float* out);

}  // namespace optionher::oc
