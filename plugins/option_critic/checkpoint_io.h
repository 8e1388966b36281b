// A small self-checking binary container for learner checkpoints.
//
// File layout: the magic "OHCKPT01", a uint64 payload size and a uint64 FNV-1a checksum of the
// payload, then the payload: named sections, each a name, an element type, an element count and
// the raw little-endian values. A truncated or altered file fails the size or checksum test, and
// a section of the wrong length names itself in the error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace optionher::oc {

class CheckpointWriter {
 public:
  void Floats(const std::string& name, const float* values, std::size_t count);
  void Doubles(const std::string& name, const double* values, std::size_t count);
  void Ints(const std::string& name, const int64_t* values, std::size_t count);
  void Text(const std::string& name, const std::string& text);

  void Int(const std::string& name, int64_t value) { Ints(name, &value, 1); }
  void Double(const std::string& name, double value) { Doubles(name, &value, 1); }
  void Floats(const std::string& name, const std::vector<float>& v) { Floats(name, v.data(), v.size()); }
  void Doubles(const std::string& name, const std::vector<double>& v) { Doubles(name, v.data(), v.size()); }
  void Ints(const std::string& name, const std::vector<int64_t>& v) { Ints(name, v.data(), v.size()); }

  // Writes header and payload to `path` (the runner makes the checkpoint folder atomic).
  void WriteFile(const std::string& path) const;

 private:
  void Section(const std::string& name, uint8_t type, std::size_t count, const void* data, std::size_t bytes);
  std::vector<char> payload_;
};

class CheckpointReader {
 public:
  // Throws UserError when the file is missing, truncated, corrupt or not a checkpoint.
  explicit CheckpointReader(const std::string& path);

  const std::string& path() const { return path_; }
  bool Has(const std::string& name) const { return sections_.count(name) > 0; }

  // Each throws UserError naming the section when it is absent, of another type or — where a
  // count is given — of another length.
  std::vector<float> Floats(const std::string& name) const;
  void Floats(const std::string& name, float* out, std::size_t count) const;
  std::vector<double> Doubles(const std::string& name) const;
  void Doubles(const std::string& name, double* out, std::size_t count) const;
  std::vector<int64_t> Ints(const std::string& name) const;
  std::string Text(const std::string& name) const;
  int64_t Int(const std::string& name) const;
  double Double(const std::string& name) const;

 private:
  struct Section {
    uint8_t type = 0;
    std::size_t count = 0;
    std::size_t offset = 0;  // into payload_
  };
  const Section& Find(const std::string& name, uint8_t type) const;
  void CheckCount(const std::string& name, const Section& s, std::size_t count) const;

  std::string path_;
  std::vector<char> payload_;
  std::map<std::string, Section> sections_;
};

uint64_t Fnv1a64(const char* data, std::size_t size);

}  // namespace optionher::oc
