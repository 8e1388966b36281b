#include "envs/fetch/fetch_settings.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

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

// The schema's default of a numeric parameter: the value a manifest that leaves it out gets.
double SchemaDefault(const Schema& schema, const std::string& name) {
  for (const auto& spec : schema) {
    if (spec.name == name) return spec.default_value.get<double>();
  }
  throw std::logic_error("Fetch schema has no parameter '" + name + "'");
}

std::string AssetsFromEnvironment() {
  const char* dir = std::getenv(kFetchAssetsVariable);
  return dir ? dir : "";
}

// The MuJoCo engine runs the model's own timing, so the Bullet timestep parameters must be left
// at their defaults (or spell out the MuJoCo values); anything else would be silently ignored.
void ResolveMujocoTiming(FetchSettings& settings, const FetchTask& task) {
  const Schema schema = FetchSchema(task);
  const bool default_mode = settings.substeps == SchemaDefault(schema, "substeps") &&
                            settings.dt == SchemaDefault(schema, "dt");
  const bool mujoco_mode = settings.substeps == kMujocoSubsteps && std::fabs(settings.dt - kMujocoTimestep) < 1e-12;
  const bool iterations_ok = settings.solver_iterations == SchemaDefault(schema, "solver_iterations") ||
                             settings.solver_iterations == kMujocoSolverIterations;
  const bool gain_ok = settings.drive_gain == 1.0;
  if (settings.arm_fold_reach != kArmFoldReach || settings.arm_max_pan != kArmMaxPan) {
    throw UserError(fmt::format("{}: arm_fold_reach and arm_max_pan configure the Bullet engine only (the workspace "
                                "of its floating gripper); engine 'mujoco' simulates the arm itself. Leave them out",
                                task.name));
  }
  if (settings.object_contact_stiffness != 0.0 || settings.object_contact_damping != 0.0) {
    throw UserError(fmt::format("{}: object_contact_stiffness and object_contact_damping configure the Bullet engine "
                                "only; engine 'mujoco' uses the model's own soft contacts. Leave them out",
                                task.name));
  }
  if (settings.weld_object_rejection != 0.0) {
    throw UserError(fmt::format("{}: weld_object_rejection configures the Bullet engine only (its drive); engine "
                                "'mujoco' solves the model's weld together with its contacts. Leave it out",
                                task.name));
  }
  if (settings.object_rolling_friction != 0.0 || settings.object_pyramidal_friction) {
    throw UserError(fmt::format("{}: object_rolling_friction and object_friction_cone configure the Bullet engine "
                                "only; engine 'mujoco' uses the model's own contacts. Leave them out",
                                task.name));
  }
  if (!(default_mode || mujoco_mode) || !iterations_ok || !gain_ok) {
    throw UserError(fmt::format(
        "{}: engine 'mujoco' always steps the model's own {} × {} s with MuJoCo's solver ({} iterations) and the raw "
        "5 cm command; substeps, dt, solver_iterations and drive_gain configure the Bullet engine only (got {} × {}, "
        "{} iterations, drive_gain {}). Leave them out, or set {}, {}, {} and 1",
        task.name, kMujocoSubsteps, kMujocoTimestep, kMujocoSolverIterations, settings.substeps, settings.dt,
        settings.solver_iterations, settings.drive_gain, kMujocoSubsteps, kMujocoTimestep, kMujocoSolverIterations));
  }
  settings.substeps = kMujocoSubsteps;
  settings.dt = kMujocoTimestep;
  settings.solver_iterations = kMujocoSolverIterations;
  settings.drive_gain = 1.0;
}

}  // namespace

Schema FetchSchema(const FetchTask& task) {
  Schema schema;
  schema.push_back(ChoiceParam("engine", kBulletEngine, {kBulletEngine, kMujocoEngine},
                               "physics: bullet (the project's floating gripper) or mujoco (Gymnasium-Robotics' "
                               "Fetch model, stepped as its v4 envs; needs model_dir)"));
  // The default is resolved when the env is built, not here, so a resolved manifest does not
  // depend on the machine's environment.
  schema.push_back(StringParam("model_dir", "",
                               fmt::format("engine mujoco: gymnasium_robotics/envs/assets of an installed "
                                           "gymnasium-robotics (holds fetch/*.xml); empty: ${}",
                                           kFetchAssetsVariable)));
  if (HasObject(task)) {
    schema.push_back(ChoiceParam("object_placement", "fixed", {"fixed", "per_run", "per_episode"},
                                 "object start: fixed (the paper's constant xy), per_run (drawn once from the "
                                 "reset seed) or per_episode (drawn every reset, as Gymnasium)"));
  }
  schema.push_back(Range(IntParam("substeps", 10, "bullet: physics steps per 0.04 s control step (reference: 20)"), 1, 400));
  schema.push_back(Range(DoubleParam("dt", 0.004, "bullet: physics timestep in seconds; substeps × dt must be 0.04 "
                                                  "(reference: 0.002)"),
                         1e-4, 0.04));
  schema.push_back(Range(IntParam("solver_iterations", 20, "bullet: constraint-solver iterations per physics step"), 1, 1000));
  schema.push_back(Range(DoubleParam("drive_gain", 1.0, "bullet: scale of the 5 cm command given to the weld drive's "
                                                        "target (1: the reference's)"),
                         0.01, 2.0));
  schema.push_back(Legacy(Range(DoubleParam("arm_fold_reach", kArmFoldReach,
                                            "bullet: the folded elbow: near the shoulder's height the wrist point "
                                            "stays this far (m) from the shoulder-lift joint, so a gripper driven "
                                            "towards the robot stops at the table's near edge; 0: no such stop"),
                                0.0, 0.6),
                          kLegacyArmFoldReach, "engine", kBulletEngine));
  schema.push_back(Legacy(Range(DoubleParam("arm_max_pan", kArmMaxPan,
                                            "bullet: the arm's sideways swing limit (rad from +x about the "
                                            "shoulder-pan axis; the reference's joint range)"),
                                0.1, 3.1416),
                          kLegacyArmMaxPan, "engine", kBulletEngine));
  if (HasObject(task)) {
    schema.push_back(Range(DoubleParam("object_contact_stiffness", 0.0,
                                       "bullet: spring constant (N/m) of every contact of the object, as MuJoCo's soft "
                                       "contacts; 0: rigid contacts (docs/ENVS.md, 'Soft object contacts')"),
                           0.0, 1e8));
    schema.push_back(Range(DoubleParam("object_contact_damping", 0.0,
                                       "bullet: damping (N·s/m) of that spring; needs object_contact_stiffness > 0"),
                           0.0, 1e6));
    schema.push_back(Range(DoubleParam("object_rolling_friction", 0.0,
                                       "bullet: rolling friction (m) of the object on the table, so that a cube "
                                       "slowing down does not pitch onto its edge; 0.003 keeps the block flat "
                                       "(docs/ENVS.md, 'Object–table friction'); 0: none"),
                           0.0, 0.05));
    schema.push_back(ChoiceParam("object_friction_cone", "isotropic", {"isotropic", "pyramidal"},
                                 "bullet: the object–table friction: isotropic (Bullet's) or pyramidal (MuJoCo's "
                                 "default cone: μ along the table's axes, μ/√2 along its diagonals)"));
    schema.push_back(Range(DoubleParam("object_contact_timeconst", 0.0,
                                       "mujoco: time constant (s) of every contact of the object (its geom's solref, "
                                       "given precedence); from 0.004 (twice the timestep) up: stiffer than the "
                                       "model's 0.02, a gripper pressing on the block no longer pushes it into the "
                                       "table (docs/ENVS.md, 'Pressing on the block'); 0: the model's own"),
                           0.0, 0.1));
    schema.push_back(Range(DoubleParam("weld_object_rejection", 0.0,
                                       "bullet: share of the object's contact force on the gripper that the drive "
                                       "cancels, as the reference's weld, solved with the contacts, does (0.95: its "
                                       "impedance; docs/ENVS.md, 'The drive against the object'); 0: none"),
                           0.0, 0.99));
    schema.push_back(Legacy(Range(DoubleParam("object_joint_damping", geometry::kObjectJointDamping,
                                              "damping of the object's free joint on each of its six degrees of "
                                              "freedom (N·s/m, N·m·s/rad): the reference model's 0.01 slows a "
                                              "spinning block within a few steps (docs/ENVS.md, 'The object's joint "
                                              "damping'); 0: none"),
                                  0.0, 1.0),
                            0.0, "engine", kBulletEngine));
  }
  return schema;
}

FetchSettings ParseFetchSettings(const Params& params, const FetchTask& task) {
  FetchSettings settings;
  settings.engine = params.String("engine");
  settings.model_dir = params.String("model_dir");
  if (settings.model_dir.empty()) settings.model_dir = AssetsFromEnvironment();
  if (HasObject(task)) settings.object_placement = PlacementFromName(params.String("object_placement"));
  settings.substeps = static_cast<int>(params.Int("substeps"));
  settings.dt = params.Double("dt");
  settings.solver_iterations = static_cast<int>(params.Int("solver_iterations"));
  settings.drive_gain = params.Double("drive_gain");
  settings.arm_fold_reach = params.Double("arm_fold_reach");
  settings.arm_max_pan = params.Double("arm_max_pan");
  if (HasObject(task)) {
    settings.object_contact_stiffness = params.Double("object_contact_stiffness");
    settings.object_contact_damping = params.Double("object_contact_damping");
    settings.object_rolling_friction = params.Double("object_rolling_friction");
    settings.object_pyramidal_friction = params.String("object_friction_cone") == "pyramidal";
    settings.weld_object_rejection = params.Double("weld_object_rejection");
    settings.object_contact_timeconst = params.Double("object_contact_timeconst");
    settings.object_joint_damping = params.Double("object_joint_damping");
    if (settings.object_contact_stiffness == 0.0 && settings.object_contact_damping != 0.0) {
      throw UserError(fmt::format("{}: object_contact_damping {} needs a spring: set object_contact_stiffness > 0 "
                                  "(e.g. 2e5 with damping 1260), or leave both out for rigid contacts",
                                  task.name, settings.object_contact_damping));
    }
  }
  if (settings.engine == kMujocoEngine) {
    ResolveMujocoTiming(settings, task);
    if (settings.object_contact_timeconst != 0.0 && settings.object_contact_timeconst < 2 * kMujocoTimestep) {
      throw UserError(fmt::format("{}: object_contact_timeconst {} s is below twice MuJoCo's timestep ({} s), where "
                                  "its contacts stop being stable; use 0 (the model's own 0.02) or {} and up",
                                  task.name, settings.object_contact_timeconst, kMujocoTimestep,
                                  2 * kMujocoTimestep));
    }
    return settings;
  }
  if (settings.object_contact_timeconst != 0.0) {
    throw UserError(fmt::format("{}: object_contact_timeconst configures the MuJoCo engine only (its soft contacts); "
                                "the Bullet engine's object contacts are set by object_contact_stiffness and "
                                "object_contact_damping. Leave it out, or add engine 'mujoco'",
                                task.name));
  }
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
  out["engine"] = settings.engine;
  if (settings.engine == kMujocoEngine) out["model_dir"] = settings.model_dir;
  if (HasObject(task)) out["object_placement"] = PlacementName(settings.object_placement);
  out["substeps"] = settings.substeps;
  out["dt"] = settings.dt;
  out["solver_iterations"] = settings.solver_iterations;
  out["drive_gain"] = settings.drive_gain;
  // Only away from the workspace that runs before these parameters had, so the snapshots of those
  // runs restore into an env given that workspace (and never into today's default one).
  if (settings.engine == kBulletEngine &&
      (settings.arm_fold_reach != kLegacyArmFoldReach || settings.arm_max_pan != kLegacyArmMaxPan)) {
    out["arm_fold_reach"] = settings.arm_fold_reach;
    out["arm_max_pan"] = settings.arm_max_pan;
  }
  // Only when on, so the snapshots (and checkpoints) of the runs made before it restore.
  if (settings.object_rolling_friction > 0) {
    out["object_rolling_friction"] = settings.object_rolling_friction;
  }
  if (settings.object_pyramidal_friction) out["object_friction_cone"] = "pyramidal";
  if (settings.weld_object_rejection > 0) out["weld_object_rejection"] = settings.weld_object_rejection;
  // Only away from what the engine ran before the parameter (Bullet: none; MuJoCo: the model's),
  // so the snapshots of those runs restore.
  if (HasObject(task) && settings.object_joint_damping != (settings.engine == kBulletEngine ? 0.0 : geometry::kObjectJointDamping)) {
    out["object_joint_damping"] = settings.object_joint_damping;
  }
  if (settings.object_contact_timeconst > 0) out["object_contact_timeconst"] = settings.object_contact_timeconst;
  // Only when set, so the snapshots (and checkpoints) of rigid-contact runs stay as they were.
  if (settings.object_contact_stiffness > 0) {
    out["object_contact_stiffness"] = settings.object_contact_stiffness;
    out["object_contact_damping"] = settings.object_contact_damping;
  }
  return out;
}

}  // namespace optionher::fetch
