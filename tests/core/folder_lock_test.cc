// One writer per folder: a second lock on the same file is refused with the holder's name, also
// for a run folder in use and for a run into a cell of a busy sweep.
#include "core/folder_lock.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/runner.h"
#include "tests/core/test_dir.h"

namespace optionher {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(FolderLock, SecondHolderIsRefusedWithTheFirstHoldersName) {
  const std::string path = testing::FreshTestDir() + "/x.lock";
  {
    const FolderLock first(path, FolderLock::Describe("first"), "folder 'x'", "wait");
    const std::string error = ErrorOf([&] { FolderLock second(path, "second", "folder 'x'", "wait for it"); });
    EXPECT_EQ(error.rfind("folder 'x' is in use by process " + std::to_string(::getpid()) + " on host ", 0), 0u)
        << error;
    EXPECT_NE(error.find(": first; wait for it"), std::string::npos) << error;
  }
  EXPECT_NO_THROW(FolderLock(path, "third", "folder 'x'", "wait")) << "released with its holder";
}

Manifest Demo() {
  return ResolveManifest(Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 10},
      "algorithm": {"name": "test_walker", "horizon": 10}, "run": {"iterations": 2}})"));
}

TEST(FolderLock, RunFolderInUseIsRefusedAndUntouched) {
  const std::string out = testing::FreshTestDir() + "/run";
  MakeDirs(out);
  const FolderLock holder(out + "/run.lock", FolderLock::Describe("optionher run --out " + out), "run folder", "wait");
  RunOptions options;
  options.out_dir = out;
  options.show_progress = false;
  const std::string error = ErrorOf([&] { RunExperiment(Demo(), options); });
  EXPECT_NE(error.find("run folder '" + out + "' is in use by process " + std::to_string(::getpid())),
            std::string::npos)
      << error;
  EXPECT_FALSE(FileExists(out + "/manifest.json"));
}

TEST(FolderLock, RunIntoACellOfABusySweepIsRefused) {
  const std::string sweep = testing::FreshTestDir();
  WriteFileAtomic(sweep + "/sweep.json", "{}");
  WriteFileAtomic(sweep + "/cell/cell.json", "{}");
  const FolderLock busy(sweep + "/sweep.lock", FolderLock::Describe("optionher sweep --out " + sweep), "sweep", "wait");
  RunOptions options;
  options.out_dir = sweep + "/cell/seed_0";
  options.resume = true;
  options.show_progress = false;
  const std::string error = ErrorOf([&] { RunExperiment(Demo(), options); });
  EXPECT_NE(error.find("the sweep folder '" + sweep + "' of this run is in use by"), std::string::npos) << error;
  EXPECT_NE(error.find("optionher sweep --out " + sweep), std::string::npos) << error;
  EXPECT_FALSE(FileExists(options.out_dir));
  // A cell the sweep itself started works under the sweep's lock.
  options.started_by_sweep = true;
  EXPECT_FALSE(RunExperiment(Demo(), options).already_done);
}

}  // namespace
}  // namespace optionher
