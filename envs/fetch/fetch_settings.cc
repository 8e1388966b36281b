#include "envs/fetch/fetch_settings.h"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.h"
#include "envs/fetch/fetch_geometry.h"

namespace optionher::fetch {

namespace {

const char* PlacementName(ObjectPlacement placement) {
  switch (placement) {
    case ObjectPlacement::kFixed: return "fixed";
    case ObjectPlacement::kPerRun: return "per_run";
    case ObjectPlacement::kPerEpisode: return "per_episode";
  }
  return "?";
}

ObjectPlacement PlacementFromName(const std::string& name) {
  if (name == "per_run") return ObjectPlacement::kPerRun;
  if (name == "per_episode") return ObjectPlacement::kPerEpisode;
  return ObjectPlacement::kFixed;  // the schema admits nothing else
}

}  // namespace

Schema FetchSchema(const FetchTask& task) {
  Schema schema;
  if (HasObject(task)) {
    schema.push_back(ChoiceParam("object_placement", "fixed", {"fixed", "per_run", "per_episode"},
                                 "object start: fixed (the paper's constant xy), per_run (drawn once from the "
                                 "reset seed) or per_episode (drawn every reset, as Gymnasium)"));
  }
  schema.push_back(Range(IntParam("substeps", 10, "physics steps per 0.04 s control step (reference: 20)"), 1, 400));
  schema.push_back(Range(DoubleParam("dt", 0.004, "physics timestep in seconds; substeps × dt must be 0.04 "
                                                  "(reference: 0.002)"),
                         1e-4, 0.04));
  schema.push_back(Range(IntParam("solver_iterations", 20, "constraint-solver iterations per physics step"), 1, 1000));
  schema.push_back(Range(DoubleParam("drive_gain", 1.0, "scale of the 5 cm command given to the weld drive's target "
                                                        "(1: the reference's)"),
                         0.01, 2.0));
  return schema;
}

FetchSettings ParseFetchSettings(const Params& params, const FetchTask& task) {
  FetchSettings settings;
  if (HasObject(task)) settings.object_placement = PlacementFromName(params.String("object_placement"));
  settings.substeps = static_cast<int>(params.Int("substeps"));
  settings.dt = params.Double("dt");
  settings.solver_iterations = static_cast<int>(params.Int("solver_iterations"));
  settings.drive_gain = params.Double("drive_gain");
  // The control period is part of the task: the action's 5 cm scale and the velocities in the
  // observation (× 0.04) refer to it, so only its split into substeps is free.
  const double period = settings.substeps * settings.dt;
  if (std::fabs(period - geometry::kControlPeriod) > 1e-9) {
    throw UserError(fmt::format("{}: substeps × dt = {} × {} = {} s, but the control period is {} s "
                                "(e.g. 10 × 0.004 or 20 × 0.002)",
                                task.name, settings.substeps, settings.dt, period, geometry::kControlPeriod));
  }
  return settings;
}

Json SettingsToJson(const FetchSettings& settings, const FetchTask& task) {
  Json out = Json::object();
  if (HasObject(task)) out["object_placement"] = PlacementName(settings.object_placement);
  out["substeps"] = settings.substeps;
  out["dt"] = settings.dt;
  out["solver_iterations"] = settings.solver_iterations;
  out["drive_gain"] = settings.drive_gain;
  return out;
}

}  // namespace optionher::fetch
