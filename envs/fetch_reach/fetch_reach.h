// `FetchReach`: move the grip site to a goal in the air (no object; fingers blocked).
#pragma once

#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

FetchTask FetchReachTask();

}  // namespace optionher::fetch
