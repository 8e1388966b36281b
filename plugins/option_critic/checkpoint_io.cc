#include "plugins/option_critic/checkpoint_io.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher::oc {

namespace {

constexpr char kMagic[8] = {'O', 'H', 'C', 'K', 'P', 'T', '0', '1'};
constexpr std::size_t kHeaderSize = sizeof(kMagic) + 2 * sizeof(uint64_t);

enum SectionType : uint8_t { kFloat32 = 1, kFloat64 = 2, kInt64 = 3, kText = 4 };

const char* TypeName(uint8_t type) {
  switch (type) {
    case kFloat32: return "float32";
    case kFloat64: return "float64";
    case kInt64: return "int64";
    case kText: return "text";
  }
  return "unknown";
}

std::size_t ElementSize(uint8_t type) {
  switch (type) {
    case kFloat32: return 4;
    case kFloat64:
    case kInt64: return 8;
    case kText: return 1;
  }
  return 0;
}

template <class T>
void Append(std::vector<char>* out, const T& value) {
  const char* p = reinterpret_cast<const char*>(&value);
  out->insert(out->end(), p, p + sizeof(T));
}

}  // namespace

uint64_t Fnv1a64(const char* data, std::size_t size) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

void CheckpointWriter::Section(const std::string& name, uint8_t type, std::size_t count, const void* data,
                               std::size_t bytes) {
  Append(&payload_, static_cast<uint32_t>(name.size()));
  payload_.insert(payload_.end(), name.begin(), name.end());
  Append(&payload_, type);
  Append(&payload_, static_cast<uint64_t>(count));
  const char* p = static_cast<const char*>(data);
  payload_.insert(payload_.end(), p, p + bytes);
}

void CheckpointWriter::Floats(const std::string& name, const float* values, std::size_t count) {
  Section(name, kFloat32, count, values, count * sizeof(float));
}
void CheckpointWriter::Doubles(const std::string& name, const double* values, std::size_t count) {
  Section(name, kFloat64, count, values, count * sizeof(double));
}
void CheckpointWriter::Ints(const std::string& name, const int64_t* values, std::size_t count) {
  Section(name, kInt64, count, values, count * sizeof(int64_t));
}
void CheckpointWriter::Text(const std::string& name, const std::string& text) {
  Section(name, kText, text.size(), text.data(), text.size());
}

void CheckpointWriter::WriteFile(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw UserError(fmt::format("cannot write checkpoint file '{}'", path));
  const uint64_t size = payload_.size();
  const uint64_t checksum = Fnv1a64(payload_.data(), payload_.size());
  out.write(kMagic, sizeof(kMagic));
  out.write(reinterpret_cast<const char*>(&size), sizeof(size));
  out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  out.write(payload_.data(), static_cast<std::streamsize>(payload_.size()));
  out.flush();
  if (!out) throw UserError(fmt::format("writing checkpoint file '{}' failed (disk full?)", path));
}

CheckpointReader::CheckpointReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw UserError(fmt::format("checkpoint file '{}' is missing: the folder was not written by this learner, or "
                                "is incomplete; resume from another checkpoint or start a fresh run",
                                path));
  }
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string restart = "resume from an earlier checkpoint or start a fresh run";
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw UserError(fmt::format("'{}' is not a learner checkpoint (bad header); {}", path, restart));
  }
  uint64_t size = 0, checksum = 0;
  std::memcpy(&size, bytes.data() + sizeof(kMagic), sizeof(size));
  std::memcpy(&checksum, bytes.data() + sizeof(kMagic) + sizeof(size), sizeof(checksum));
  if (bytes.size() - kHeaderSize != size) {
    throw UserError(fmt::format("checkpoint '{}' is truncated or padded: the header announces {} payload bytes, the "
                                "file holds {} (an interrupted write?); {}",
                                path, size, bytes.size() - kHeaderSize, restart));
  }
  payload_.assign(bytes.begin() + kHeaderSize, bytes.end());
  if (Fnv1a64(payload_.data(), payload_.size()) != checksum) {
    throw UserError(fmt::format("checkpoint '{}' is corrupt (checksum mismatch); {}", path, restart));
  }
  std::size_t pos = 0;
  auto take = [&](void* out, std::size_t n) {
    if (pos + n > payload_.size()) {
      throw UserError(fmt::format("checkpoint '{}' has a malformed section table; {}", path, restart));
    }
    std::memcpy(out, payload_.data() + pos, n);
    pos += n;
  };
  while (pos < payload_.size()) {
    uint32_t name_size = 0;
    take(&name_size, sizeof(name_size));
    std::string name(name_size, '\0');
    take(name.data(), name_size);
    Section s;
    uint64_t count = 0;
    take(&s.type, sizeof(s.type));
    take(&count, sizeof(count));
    s.count = count;
    s.offset = pos;
    const std::size_t bytes_needed = s.count * ElementSize(s.type);
    if (ElementSize(s.type) == 0 || pos + bytes_needed > payload_.size()) {
      throw UserError(fmt::format("checkpoint '{}' has a malformed section '{}'; {}", path, name, restart));
    }
    pos += bytes_needed;
    sections_[name] = s;
  }
}

const CheckpointReader::Section& CheckpointReader::Find(const std::string& name, uint8_t type) const {
  const auto it = sections_.find(name);
  if (it == sections_.end()) {
    throw UserError(fmt::format("checkpoint '{}' has no '{}': it was written by another learner or version; resume "
                                "with the manifest that wrote it, or start a fresh run",
                                path_, name));
  }
  if (it->second.type != type) {
    throw UserError(fmt::format("checkpoint '{}': '{}' holds {} values where {} are expected", path_, name,
                                TypeName(it->second.type), TypeName(type)));
  }
  return it->second;
}

void CheckpointReader::CheckCount(const std::string& name, const Section& s, std::size_t count) const {
  if (s.count != count) {
    throw UserError(fmt::format("checkpoint '{}': '{}' holds {} values but this run needs {} — it was written with "
                                "a different configuration (network shape, options, env or algorithm); resume with "
                                "the manifest that wrote it, or start a fresh run",
                                path_, name, s.count, count));
  }
}

std::vector<float> CheckpointReader::Floats(const std::string& name) const {
  const Section& s = Find(name, kFloat32);
  std::vector<float> out(s.count);
  std::memcpy(out.data(), payload_.data() + s.offset, s.count * sizeof(float));
  return out;
}

void CheckpointReader::Floats(const std::string& name, float* out, std::size_t count) const {
  const Section& s = Find(name, kFloat32);
  CheckCount(name, s, count);
  std::memcpy(out, payload_.data() + s.offset, count * sizeof(float));
}

std::vector<double> CheckpointReader::Doubles(const std::string& name) const {
  const Section& s = Find(name, kFloat64);
  std::vector<double> out(s.count);
  std::memcpy(out.data(), payload_.data() + s.offset, s.count * sizeof(double));
  return out;
}

void CheckpointReader::Doubles(const std::string& name, double* out, std::size_t count) const {
  const Section& s = Find(name, kFloat64);
  CheckCount(name, s, count);
  std::memcpy(out, payload_.data() + s.offset, count * sizeof(double));
}

std::vector<int64_t> CheckpointReader::Ints(const std::string& name) const {
  const Section& s = Find(name, kInt64);
  std::vector<int64_t> out(s.count);
  std::memcpy(out.data(), payload_.data() + s.offset, s.count * sizeof(int64_t));
  return out;
}

std::string CheckpointReader::Text(const std::string& name) const {
  const Section& s = Find(name, kText);
  return std::string(payload_.data() + s.offset, s.count);
}

int64_t CheckpointReader::Int(const std::string& name) const {
  const Section& s = Find(name, kInt64);
  CheckCount(name, s, 1);
  int64_t v;
  std::memcpy(&v, payload_.data() + s.offset, sizeof(v));
  return v;
}

double CheckpointReader::Double(const std::string& name) const {
  const Section& s = Find(name, kFloat64);
  CheckCount(name, s, 1);
  double v;
  std::memcpy(&v, payload_.data() + s.offset, sizeof(v));
  return v;
}

}  // namespace optionher::oc
