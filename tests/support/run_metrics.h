// Metrics for comparing runs: one iteration's metrics, or a run folder's metrics.jsonl, without
// the timing keys, which legitimately differ between two runs of the same manifest and seed.
#pragma once

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/runner.h"

namespace optionher::testing {

inline nlohmann::json WithoutTimings(nlohmann::json m) {
  for (auto it = m.begin(); it != m.end();) it = IsTimingMetric(it.key()) ? m.erase(it) : std::next(it);
  return m;
}

inline std::vector<nlohmann::json> MetricsWithoutTiming(const std::string& run_dir) {
  std::vector<nlohmann::json> out;
  for (const auto& line : ReadCompleteLines(run_dir + "/metrics.jsonl")) out.push_back(WithoutTimings(nlohmann::json::parse(line)));
  return out;
}

// A file's bytes, e.g. to compare two checkpoints.
inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace optionher::testing
