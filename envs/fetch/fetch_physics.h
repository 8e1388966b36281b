// The physics a Fetch task runs on, seen from the task logic (FetchEnv, the observation, the
// scripted controllers): one episode's world with its control step and the read-outs the
// observation needs, and the engine that builds such worlds.
//
// Two engines implement it: "bullet" (FetchWorld, the project's own floating-gripper scene) and
// "mujoco" (MujocoWorld, Gymnasium-Robotics' Fetch model stepped as its v4 environments do).
// Everything random (goal, object xy) is drawn by the task logic, so both engines start the same
// seed from the same goal and object placement.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/vec3.h"

namespace optionher::fetch {

// One episode's scene, from its reset to its last step.
class FetchPhysics {
 public:
  virtual ~FetchPhysics() = default;

  // One 0.04 s control step. `displacement` (metres, world frame) is added to the gripper's
  // current position to give this step's target; `finger_opening_change` (the action's a[3])
  // moves each finger's target relative to its current opening; blocked fingers ignore it.
  virtual void Step(const Vec3& displacement, double finger_opening_change) = 0;

  virtual Vec3 GripSitePosition() const = 0;
  virtual Vec3 GripSiteVelocity() const = 0;  // world frame, m/s
  // (right, left) finger openings in metres and their rates; exactly 0 when blocked.
  virtual std::array<double, 2> FingerPositions() const = 0;
  virtual std::array<double, 2> FingerVelocities() const = 0;

  virtual bool has_object() const = 0;
  virtual Vec3 ObjectPosition() const = 0;
  virtual Vec3 ObjectVelocity() const = 0;
  virtual Vec3 ObjectAngularVelocity() const = 0;
  virtual std::array<double, 9> ObjectRotation() const = 0;  // row-major world rotation matrix
};

// Builds the worlds of one env. Built once per env (expensive set-up such as loading a model
// happens here, so a bad model directory is reported when the env is built); every episode
// then starts a fresh world from it.
class FetchEngine {
 public:
  virtual ~FetchEngine() = default;
  // A world at the task's start state with the object (if any) at `object_xy`.
  virtual std::unique_ptr<FetchPhysics> NewEpisode(const std::array<double, 2>& object_xy) const = 0;
};

// Engines register themselves by name (the values of the Fetch parameter `engine`).
using FetchEngineFactory =
    std::function<std::unique_ptr<FetchEngine>(const FetchTask& task, const FetchSettings& settings)>;

struct FetchEngineRegistrar {
  FetchEngineRegistrar(const std::string& name, FetchEngineFactory factory);
};

// Throws UserError naming the registered engines when `name` is not one of them.
std::unique_ptr<FetchEngine> MakeFetchEngine(const std::string& name, const FetchTask& task,
                                             const FetchSettings& settings);
std::vector<std::string> FetchEngineNames();

}  // namespace optionher::fetch
