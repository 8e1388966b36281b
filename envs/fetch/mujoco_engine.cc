// The "mujoco" engine: one MujocoFetchModel per env (loaded and set up when the env is built),
// one mjData per episode, reused from a finished episode when one is spare.
#include <vector>

#include <mujoco/mujoco.h>

#include "core/provenance.h"
#include "envs/fetch/fetch_physics.h"
#include "envs/fetch/mujoco_model.h"
#include "envs/fetch/mujoco_world.h"

namespace optionher::fetch {

namespace {

class MujocoEngine : public FetchEngine {
 public:
  MujocoEngine(const FetchTask& task, const FetchSettings& settings)
      : model_(task, settings) {}

  ~MujocoEngine() override {
    for (mjData* data : spare_) mj_deleteData(data);
  }

  std::unique_ptr<FetchPhysics> NewEpisode(const std::array<double, 2>& object_xy) const override {
    mjData* data = nullptr;
    if (spare_.empty()) {
      data = mj_makeData(model_.model());
    } else {
      data = spare_.back();
      spare_.pop_back();
    }
    // The world hands its mjData back when its episode is over; an engine outlives its worlds.
    MujocoWorld::Data lease(data, [this](mjData* finished) { spare_.push_back(finished); });
    return std::make_unique<MujocoWorld>(model_, std::move(lease), object_xy);
  }

 private:
  MujocoFetchModel model_;
  mutable std::vector<mjData*> spare_;
};

// provenance.json records the MuJoCo library the run used (not just the headers it was built with).
const ProvenanceLibrary kMujocoVersion("mujoco", [] { return std::string(mj_versionString()); });

const FetchEngineRegistrar kMujoco(kMujocoEngine, [](const FetchTask& task, const FetchSettings& settings) {
  return std::make_unique<MujocoEngine>(task, settings);
});

}  // namespace

}  // namespace optionher::fetch
