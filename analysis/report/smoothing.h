// The paper's curve smoothing: a trailing moving average over the last `window` logged values.
#pragma once

#include <vector>

namespace optionher::report {

// out[i] = mean of values[max(0, i - window + 1) .. i]. The first window - 1 points average what
// exists so far. Each window is summed oldest to newest, exactly like the runner's summary.json,
// so the last point equals its `<metric>_window20` bit for bit.
std::vector<double> TrailingMean(const std::vector<double>& values, int window);

// The final value of a run: TrailingMean(values, window).back(). Requires a non-empty series.
double FinalValue(const std::vector<double>& values, int window);

}  // namespace optionher::report
