// The "bullet" engine: a fresh FetchWorld (the project's own scene) for every episode.
#include "envs/fetch/fetch_physics.h"
#include "envs/fetch/fetch_world.h"

namespace optionher::fetch {

namespace {

class BulletEngine : public FetchEngine {
 public:
  BulletEngine(FetchTask task, FetchSettings settings) : task_(std::move(task)), settings_(std::move(settings)) {}

  std::unique_ptr<FetchPhysics> NewEpisode(const std::array<double, 2>& object_xy) const override {
    return std::make_unique<FetchWorld>(task_, settings_, object_xy);
  }

 private:
  FetchTask task_;
  FetchSettings settings_;
};

const FetchEngineRegistrar kBullet(kBulletEngine, [](const FetchTask& task, const FetchSettings& settings) {
  return std::make_unique<BulletEngine>(task, settings);
});

}  // namespace

}  // namespace optionher::fetch
