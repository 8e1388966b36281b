// One live progress line on a terminal; plain periodic lines otherwise (Slurm logs, CI).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace optionher {

class ProgressLine {
 public:
  // `plain_every`: when not on a terminal, print every N updates (and the last).
  ProgressLine(long long total, long long plain_every, std::FILE* out = stderr);
  // `done` units finished; `text` is the status after the counter, e.g. "success 0.42 | 6100 steps/s".
  void Update(long long done, const std::string& text);
  void Finish(const std::string& text);
  bool interactive() const { return interactive_; }

  static std::string FormatDuration(double seconds);

 private:
  long long total_;
  long long plain_every_;
  std::FILE* out_;
  bool interactive_;
  long long first_done_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  size_t last_width_ = 0;
};

}  // namespace optionher
