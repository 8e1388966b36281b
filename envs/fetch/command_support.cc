#include "envs/fetch/command_support.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher::fetch {

std::unique_ptr<FetchEnv> MakeFetchEnv(const std::string& env_name, const nlohmann::json& params,
                                       const std::string& command) {
  std::unique_ptr<GoalEnv> env = MakeEnv(env_name, params);
  auto* fetch = dynamic_cast<FetchEnv*>(env.get());
  if (!fetch) {
    throw UserError(fmt::format("{}: '{}' is not a Fetch task (FetchReach, FetchPush, FetchSlide, FetchPickAndPlace)",
                                command, env_name));
  }
  env.release();
  return std::unique_ptr<FetchEnv>(fetch);
}

}  // namespace optionher::fetch
