#include "core/progress.h"

#include <unistd.h>

#include <fmt/format.h>

namespace optionher {

ProgressLine::ProgressLine(long long total, long long plain_every, std::FILE* out)
    : total_(total), plain_every_(plain_every < 1 ? 1 : plain_every), out_(out),
      interactive_(::isatty(::fileno(out)) != 0), start_(std::chrono::steady_clock::now()), last_draw_() {}

std::string ProgressLine::FormatDuration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "?";
  const long long s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

void ProgressLine::Update(long long done, const std::string& text) {
  const auto now = std::chrono::steady_clock::now();
  if (first_done_ < 0) {
    // ETA counts from the first update so a resumed run does not look instantaneous.
    first_done_ = done > 0 ? done - 1 : 0;
    start_ = now;
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const long long progressed = done - first_done_;
  const double eta = progressed > 0 ? elapsed / progressed * (total_ - done) : -1.0;
  const std::string line = fmt::format("[{}/{}] {} | ETA {}", done, total_, text, FormatDuration(eta));
  if (interactive_) {
    if (done < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    std::string padded = line;
    if (padded.size() < last_width_) padded.append(last_width_ - padded.size(), ' ');
    last_width_ = line.size();
    std::fprintf(out_, "\r%s", padded.c_str());
  } else if (done % plain_every_ == 0 || done == total_) {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void ProgressLine::Finish(const std::string& text) {
  if (interactive_ && last_width_ > 0) std::fprintf(out_, "\n");
  if (!text.empty()) std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

}  // namespace optionher
