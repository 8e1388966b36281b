// Crash-safe file output: results, metrics and checkpoints never exist half-written.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace optionher {

// Writes `content` to `path` via a temporary file in the same folder, fsync and rename: readers
// see the old file or the new one, never a mix.
void WriteFileAtomic(const std::string& path, const std::string& content);

std::string ReadFile(const std::string& path);  // throws UserError when unreadable
bool FileExists(const std::string& path);
void MakeDirs(const std::string& path);         // mkdir -p; throws UserError on failure
void RemoveAll(const std::string& path);

// Appends lines to a file, flushing each one so an interrupted run keeps every finished line.
class LineAppender {
 public:
  explicit LineAppender(const std::string& path);
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  void Append(const std::string& line);  // adds the newline

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// The complete lines of a text file (a trailing partial line from a crash is dropped).
std::vector<std::string> ReadCompleteLines(const std::string& path);

}  // namespace optionher
