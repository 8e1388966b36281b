// The parameters every Fetch task accepts (its schema) and their validated, resolved form.
#pragma once

#include <string>

#include "core/params.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/reach_clamp.h"

namespace optionher::fetch {

enum class ObjectPlacement {
  kFixed,       // the paper's constant start (FetchTask::fixed_object_xy)
  kPerRun,      // drawn once from the seed of the latest seeded Reset, then kept
  kPerEpisode,  // drawn at every reset (Gymnasium's behaviour)
};

// The physics engines (FetchEngine implementations) a Fetch task can run on.
inline constexpr const char* kBulletEngine = "bullet";
inline constexpr const char* kMujocoEngine = "mujoco";

// The MuJoCo engine always steps the model as Gymnasium-Robotics does: 20 substeps of the model's
// own 2 ms timestep, Newton solver with MuJoCo's default 100 iterations, the raw 5 cm command.
inline constexpr int kMujocoSubsteps = 20;
inline constexpr double kMujocoTimestep = 0.002;
inline constexpr int kMujocoSolverIterations = 100;

// Where the MuJoCo engine looks for the model files when `model_dir` is not given.
inline constexpr const char* kFetchAssetsVariable = "OPTIONHER_FETCH_ASSETS";

struct FetchSettings {
  std::string engine = kBulletEngine;
  // MuJoCo only: gymnasium_robotics/envs/assets (holds fetch/*.xml); the parameter's empty
  // default resolves to $OPTIONHER_FETCH_ASSETS.
  std::string model_dir;
  ObjectPlacement object_placement = ObjectPlacement::kFixed;
  int substeps = 10;
  double dt = 0.004;
  int solver_iterations = 20;
  double drive_gain = 1.0;  // scale of the 5 cm command (the reference: 1)
  // Object tasks, Bullet only: a spring-damper on every contact of the object (N/m, N·s/m), as
  // MuJoCo's soft contacts are; stiffness 0 keeps Bullet's rigid contacts (the default).
  double object_contact_stiffness = 0.0;
  double object_contact_damping = 0.0;
  // Object tasks, Bullet only: rolling friction (m) of the object's contacts with the table, which
  // keeps a μ = 1 cube from pitching onto its leading edge as it slows (docs/ENVS.md,
  // "Object–table friction"); 0: none (the default).
  double object_rolling_friction = 0.0;
  // Object tasks, Bullet only: the shape of the object–table friction. Isotropic (Bullet's own:
  // μ·N against the sliding direction, whatever it is) or pyramidal (MuJoCo's default cone, its
  // edges along the table's axes: μ·N along an axis, μ·N/√2 along a diagonal; docs/ENVS.md,
  // "Object–table friction").
  bool object_pyramidal_friction = false;
  // Object tasks, Bullet only: the share of the object's contact force on the gripper that the
  // drive cancels, as the reference's weld does (it is solved together with the contacts, so it
  // resists any push on the gripper with the share d = 0.95 of a rigid constraint); 0: the drive
  // ignores the object (the default).
  double weld_object_rejection = 0.0;
  // Object tasks: damping of the object's free joint, per degree of freedom (N·s/m on the three
  // translations, N·m·s/rad on the three rotations); the default is the reference model's
  // `<joint type="free" damping="0.01">` on both engines (docs/ENVS.md, "The object's joint
  // damping"). Bullet runs recorded before the parameter had none (its legacy value 0).
  double object_joint_damping = geometry::kObjectJointDamping;
  // Object tasks, MuJoCo only: the time constant (s) of every contact of the object — solref[0] of
  // its geom, which then decides the contacts it is in (solmix) — so that the reference's soft
  // object contacts can be made stiffer; 0: the model's own (0.02 s, the default).
  double object_contact_timeconst = 0.0;
  // Bullet only: the floating gripper's workspace (reach_clamp.h): the folded elbow's stop and the
  // sideways swing limit.
  double arm_fold_reach = kArmFoldReach;
  double arm_max_pan = kArmMaxPan;
};

// Error-reduction parameter of the rigid constraints (orientation hold, finger stops): each
// substep closes this fraction of their error.
inline constexpr double kConstraintErp = 0.2;

Schema FetchSchema(const FetchTask& task);

// Reads validated parameters; throws UserError when they are inconsistent (substeps × dt must
// equal the 0.04 s control period; the MuJoCo engine takes no Bullet timestep settings, see
// kMujocoSubsteps).
FetchSettings ParseFetchSettings(const Params& params, const FetchTask& task);

// The resolved parameters as JSON (what Snapshot records and the commands print).
Json SettingsToJson(const FetchSettings& settings, const FetchTask& task);

}  // namespace optionher::fetch
