// `FetchPickAndPlace`: grasp a block and carry it to a goal on the table or up to 45 cm above
// it (fingers driven by action[3]).
#pragma once

#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

FetchTask FetchPickAndPlaceTask();

}  // namespace optionher::fetch
