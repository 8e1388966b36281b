// Error types shared by every layer. A UserError is bad input a person can fix (exit code 2);
// anything else escaping to main() is a bug or an environment failure (exit code 1).
#pragma once

#include <stdexcept>
#include <string>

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

// A learner produced a non-finite loss, gradient or parameter (or a quantity it guards went out
// of bounds) during `iteration`. The runner stops the run there with status "diverged", records
// the details in summary.json and never checkpoints the non-finite state, so the last finite
// checkpoint can be resumed with a changed switch.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(int iteration, std::string quantity, double max_log_ratio, std::string advice)
      : std::runtime_error("diverged at iteration " + std::to_string(iteration) + ": " + quantity +
                           " is not finite (largest log importance ratio seen " +
                           std::to_string(max_log_ratio) + ")" + (advice.empty() ? "" : "; " + advice)),
        iteration_(iteration),
        quantity_(std::move(quantity)),
        max_log_ratio_(max_log_ratio),
        advice_(std::move(advice)) {}
  int iteration() const { return iteration_; }
  const std::string& quantity() const { return quantity_; }  // e.g. "policy loss", "value gradient"
  double max_log_ratio() const { return max_log_ratio_; }
  const std::string& advice() const { return advice_; }  // the switch that avoids it, if known

 private:
  int iteration_;
  std::string quantity_;
  double max_log_ratio_;
  std::string advice_;
};

}  // namespace optionher
