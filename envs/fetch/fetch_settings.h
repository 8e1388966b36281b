// The parameters every Fetch task accepts (its schema) and their validated, resolved form.
#pragma once

#include "core/params.h"
#include "envs/fetch/fetch_task.h"

namespace optionher::fetch {

enum class ObjectPlacement {
  kFixed,       // the paper's constant start (FetchTask::fixed_object_xy)
  kPerRun,      // drawn once from the seed of the latest seeded Reset, then kept
  kPerEpisode,  // drawn at every reset (Gymnasium's behaviour)
};

struct FetchSettings {
  ObjectPlacement object_placement = ObjectPlacement::kFixed;
  int substeps = 10;
  double dt = 0.004;
  int solver_iterations = 20;
  double drive_gain = 1.0;  // scale of the 5 cm command (the reference: 1)
};

// Error-reduction parameter of the rigid constraints (orientation hold, finger stops): each
// substep closes this fraction of their error.
inline constexpr double kConstraintErp = 0.2;

Schema FetchSchema(const FetchTask& task);

// Reads validated parameters; throws UserError when they are inconsistent (substeps × dt must
// equal the 0.04 s control period).
FetchSettings ParseFetchSettings(const Params& params, const FetchTask& task);

// The resolved parameters as JSON (what Snapshot records and the commands print).
Json SettingsToJson(const FetchSettings& settings, const FetchTask& task);

}  // namespace optionher::fetch
