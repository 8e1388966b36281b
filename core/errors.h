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

}  // namespace optionher
