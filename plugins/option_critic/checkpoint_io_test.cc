#include "plugins/option_critic/checkpoint_io.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher::oc {
namespace {

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("optionher_ckpt_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string WriteSample(const std::string& name) {
  CheckpointWriter w;
  w.Floats("params", std::vector<float>{1.5f, -2.0f, 3.25f});
  w.Doubles("sums", std::vector<double>{0.1, 0.2});
  w.Int("iterations", 42);
  w.Text("config", "{\"options\":2}");
  const std::string path = TempFile(name);
  w.WriteFile(path);
  return path;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, RoundTripsEverySectionType) {
  const std::string path = WriteSample("roundtrip");
  const CheckpointReader r(path);
  EXPECT_EQ(r.Floats("params"), (std::vector<float>{1.5f, -2.0f, 3.25f}));
  EXPECT_EQ(r.Doubles("sums"), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(r.Int("iterations"), 42);
  EXPECT_EQ(r.Text("config"), "{\"options\":2}");
  std::vector<float> out(3);
  r.Floats("params", out.data(), 3);
  EXPECT_EQ(out[2], 3.25f);
  std::filesystem::remove(path);
}

TEST(Checkpoint, ATruncatedFileIsRefused) {
  const std::string path = WriteSample("truncated");
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5);
  EXPECT_NE(ErrorOf([&] { CheckpointReader r(path); }).find("truncated"), std::string::npos);
  std::filesystem::resize_file(path, 10);
  EXPECT_NE(ErrorOf([&] { CheckpointReader r(path); }).find("not a learner checkpoint"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Checkpoint, AnAlteredByteFailsTheChecksum) {
  const std::string path = WriteSample("corrupt");
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-3, std::ios::end);
    f.put('X');
  }
  EXPECT_NE(ErrorOf([&] { CheckpointReader r(path); }).find("corrupt"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Checkpoint, WrongLengthsAndMissingSectionsNameTheSection) {
  const std::string path = WriteSample("mismatch");
  const CheckpointReader r(path);
  std::vector<float> out(5);
  const std::string wrong = ErrorOf([&] { r.Floats("params", out.data(), 5); });
  EXPECT_NE(wrong.find("'params' holds 3 values but this run needs 5"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { r.Int("missing"); }).find("has no 'missing'"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { r.Doubles("params"); }).find("float32"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Checkpoint, AMissingFileIsAUserError) {
  EXPECT_NE(ErrorOf([&] { CheckpointReader r(TempFile("nonexistent")); }).find("missing"), std::string::npos);
}

}  // namespace
}  // namespace optionher::oc
