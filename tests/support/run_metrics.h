// A run folder's metrics for comparing runs: metrics.jsonl without the timing keys, which
// legitimately differ between two runs of the same manifest and seed.
#pragma once

#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/runner.h"

namespace optionher::testing {

inline std::vector<nlohmann::json> MetricsWithoutTiming(const std::string& run_dir) {
  std::vector<nlohmann::json> out;
  for (const auto& line : ReadCompleteLines(run_dir + "/metrics.jsonl")) {
    nlohmann::json m = nlohmann::json::parse(line);
    for (auto it = m.begin(); it != m.end();) it = IsTimingMetric(it.key()) ? m.erase(it) : std::next(it);
    out.push_back(m);
  }
  return out;
}

}  // namespace optionher::testing
