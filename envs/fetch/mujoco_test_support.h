// Where the MuJoCo engine's tests find Gymnasium-Robotics' Fetch model files (test code only).
// The project does not ship them: the build's OPTIONHER_FETCH_TEST_ASSETS directory is used when
// it exists, else $OPTIONHER_FETCH_ASSETS; tests skip (saying what to set) when neither has them.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/fetch/fetch_settings.h"

namespace optionher::fetch::testing {

inline bool HoldsFetchModels(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && std::filesystem::is_regular_file(std::filesystem::path(dir) / "fetch" / "push.xml", ec);
}

// The model directory for tests, or "" when there is none.
inline std::string MujocoTestAssets() {
  if (HoldsFetchModels(OPTIONHER_FETCH_TEST_ASSETS)) return OPTIONHER_FETCH_TEST_ASSETS;
  const char* from_environment = std::getenv(kFetchAssetsVariable);
  return from_environment && HoldsFetchModels(from_environment) ? from_environment : "";
}

inline constexpr const char* kNoMujocoAssets =
    "Gymnasium-Robotics' Fetch model files are not available: set OPTIONHER_FETCH_ASSETS to "
    "gymnasium_robotics/envs/assets (or configure with -DOPTIONHER_FETCH_TEST_ASSETS=DIR) to run this test";

// Env parameters selecting the MuJoCo engine on the test model files.
inline nlohmann::json MujocoParams(nlohmann::json params = nlohmann::json::object()) {
  params["engine"] = kMujocoEngine;
  params["model_dir"] = MujocoTestAssets();
  return params;
}

}  // namespace optionher::fetch::testing

// Skips the current test when the model files are missing.
#define OPTIONHER_REQUIRE_MUJOCO_ASSETS()                                                   \
  do {                                                                                      \
    if (::optionher::fetch::testing::MujocoTestAssets().empty()) {                          \
      GTEST_SKIP() << ::optionher::fetch::testing::kNoMujocoAssets;                         \
    }                                                                                       \
  } while (0)
