// `FetchPush`: push a 5 cm block across the table to a goal on the table (fingers blocked).
#pragma once

#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

FetchTask FetchPushTask();

}  // namespace optionher::fetch
