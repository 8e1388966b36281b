// Error types shared by every layer. A UserError is bad input a person can fix (exit code 2);
// anything else escaping to main() is a bug or an environment failure (exit code 1).
#pragma once

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace optionher {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A UserError located at a JSON path inside a manifest, e.g. "algorithm.options".
class ValidationError : public UserError {
 public:
  ValidationError(std::string path, const std::string& message)
      : UserError(path.empty() ? message : path + ": " + message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Every problem found in one piece of input (a manifest, a parameter block), sorted by path, so
// that one `validate` shows them all. what() lists them one per line.
class ValidationErrors : public UserError {
 public:
  explicit ValidationErrors(std::vector<ValidationError> errors)
      : UserError(Describe(errors)), errors_(std::move(errors)) {}
  const std::vector<ValidationError>& errors() const { return errors_; }

 private:
  static std::string Describe(const std::vector<ValidationError>& errors) {
    std::string text = std::to_string(errors.size()) + " problems:";
    for (const auto& e : errors) text += std::string("\n  ") + e.what();
    return text;
  }
  std::vector<ValidationError> errors_;
};

// Paths compare with their list indices as numbers: "wrappers[2]" sorts before "wrappers[10]".
inline bool PathLess(const std::string& a, const std::string& b) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && digit(a[i_end])) ++i_end;
      while (j_end < b.size() && digit(b[j_end])) ++j_end;
      const std::string x = a.substr(i, i_end - i), y = b.substr(j, j_end - j);
      // Compare by length once leading zeros are gone, then digit by digit: no overflow.
      const std::string xs = x.substr(std::min(x.find_first_not_of('0'), x.size()));
      const std::string ys = y.substr(std::min(y.find_first_not_of('0'), y.size()));
      if (xs.size() != ys.size()) return xs.size() < ys.size();
      if (xs != ys) return xs < ys;
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// Throws nothing when `errors` is empty, the error itself when there is one (so a single problem
// reads as it always did), and ValidationErrors sorted by path when there are several.
inline void ThrowIfAny(std::vector<ValidationError> errors) {
  if (errors.empty()) return;
  std::stable_sort(errors.begin(), errors.end(),
                   [](const ValidationError& a, const ValidationError& b) { return PathLess(a.path(), b.path()); });
  if (errors.size() == 1) throw errors.front();
  throw ValidationErrors(std::move(errors));
}

// A number a learner read when it stopped, e.g. {"max_log_ratio", "largest log importance ratio",
// 87.5}: printed in the message under its label and recorded in summary.json under its key.
struct DivergenceReading {
  std::string key;
  std::string label;
  double value;
};

// The largest log importance ratio of an iteration (the `max_log_ratio` metric), as the runner and
// the learners that use importance ratios report it.
inline DivergenceReading LogImportanceRatioReading(double max_log_ratio) {
  return {"max_log_ratio", "largest log importance ratio", max_log_ratio};
}

// A learner produced a non-finite loss, gradient or parameter (or a quantity it guards went out
// of bounds) during `iteration`. The runner stops the run there with status "diverged", records
// the details in summary.json and never checkpoints the non-finite state, so the last finite
// checkpoint can be resumed with a changed switch.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(int iteration, std::string quantity, std::vector<DivergenceReading> readings, std::string advice)
      : std::runtime_error(Message(iteration, quantity, readings, advice)),
        iteration_(iteration),
        quantity_(std::move(quantity)),
        readings_(std::move(readings)),
        advice_(std::move(advice)) {}
  int iteration() const { return iteration_; }
  const std::string& quantity() const { return quantity_; }  // e.g. "policy loss", "value gradient"
  // What the learner read this iteration that bears on the overflow (the largest log-ratios, the
  // largest log-std). summary.json keeps the finite ones; the message shows them all.
  const std::vector<DivergenceReading>& readings() const { return readings_; }
  const std::string& advice() const { return advice_; }  // the switch that avoids it, if known

 private:
  static std::string Message(int iteration, const std::string& quantity, const std::vector<DivergenceReading>& readings,
                             const std::string& advice) {
    std::ostringstream out;
    out << "diverged at iteration " << iteration << ": " << quantity << " is not finite";
    for (size_t i = 0; i < readings.size(); ++i) {
      out << (i == 0 ? " (" : ", ") << readings[i].label << " " << readings[i].value;
    }
    if (!readings.empty()) out << ")";
    if (!advice.empty()) out << "; " << advice;
    return out.str();
  }

  int iteration_;
  std::string quantity_;
  std::vector<DivergenceReading> readings_;
  std::string advice_;
};

}  // namespace optionher
