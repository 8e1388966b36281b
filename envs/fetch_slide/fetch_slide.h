// `FetchSlide`: strike a puck so that it slides over a low-friction table to a goal that is
// mostly beyond the arm's reach (fingers blocked).
#pragma once

#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

FetchTask FetchSlideTask();

}  // namespace optionher::fetch
