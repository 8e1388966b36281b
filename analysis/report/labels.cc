#include "analysis/report/labels.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>

namespace optionher::report {

namespace {

constexpr std::array<const char*, 4> kPaperTasks = {"Reach", "Push", "Slide", "PickAndPlace"};

size_t PaperTaskRank(const std::string& task) {
  const auto it = std::find(kPaperTasks.begin(), kPaperTasks.end(), task);
  return static_cast<size_t>(it - kPaperTasks.begin());  // kPaperTasks.size() for other tasks
}

// "MOC-2HER" -> ("MOC", rank of "-2HER"): plain, -HER, -2HER, then anything else.
std::pair<std::string, int> SplitAlgorithm(const std::string& label) {
  const size_t dash = label.find('-');
  const std::string base = label.substr(0, dash);
  const std::string suffix = dash == std::string::npos ? "" : label.substr(dash);
  const int rank = suffix.empty() ? 0 : suffix == "-HER" ? 1 : suffix == "-2HER" ? 2 : 3;
  return {base, rank};
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string PluginName(const Json& block) {
  if (block.is_string()) return block.get<std::string>();
  if (block.is_object() && block.contains("name") && block["name"].is_string()) return block["name"];
  return "";
}

void Flatten(const Json& value, const std::string& path, std::map<std::string, Json>& out) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) Flatten(child, path.empty() ? key : path + "." + key, out);
  } else if (value.is_array() && path == "wrappers") {
    for (const auto& wrapper : value) {
      const std::string name = PluginName(wrapper);
      if (wrapper.is_object()) {
        Flatten(wrapper, path + "." + name, out);
      } else {
        out[path + "." + name + ".name"] = name;
      }
    }
  } else {
    out[path] = value;
  }
}

}  // namespace

std::string RowKey::Label() const { return variant.empty() ? algorithm : algorithm + " [" + variant + "]"; }

bool RowKey::operator==(const RowKey& o) const {
  return algorithm == o.algorithm && variant == o.variant && options == o.options;
}

bool RowLess(const RowKey& a, const RowKey& b) {
  const auto sa = SplitAlgorithm(a.algorithm), sb = SplitAlgorithm(b.algorithm);
  if (sa != sb) return sa < sb;
  if (a.algorithm != b.algorithm) return a.algorithm < b.algorithm;
  if (a.variant != b.variant) return NaturalLess(a.variant, b.variant);
  return a.options < b.options;  // nullopt first
}

std::string AlgorithmLabel(const Json& manifest) {
  std::string label = Upper(PluginName(manifest.value("algorithm", Json())));
  if (manifest.contains("wrappers") && manifest["wrappers"].is_array()) {
    for (const auto& wrapper : manifest["wrappers"]) label += "-" + Upper(PluginName(wrapper));
  }
  return label;
}

std::optional<long long> OptionsCount(const Json& manifest) {
  const Json algorithm = manifest.value("algorithm", Json());
  if (algorithm.is_object() && algorithm.contains("options") && algorithm["options"].is_number_integer()) {
    return algorithm["options"].get<long long>();
  }
  return std::nullopt;
}

std::string TaskLabel(const std::string& env_name) {
  const std::string prefix = "Fetch";
  if (env_name.size() > prefix.size() && env_name.compare(0, prefix.size(), prefix) == 0) {
    return env_name.substr(prefix.size());
  }
  return env_name;
}

bool TaskLess(const std::string& a, const std::string& b) {
  const size_t ra = PaperTaskRank(a), rb = PaperTaskRank(b);
  if (ra != rb) return ra < rb;
  return a < b;
}

std::map<std::string, Json> ComparableConfig(const Json& manifest) {
  Json config = manifest;
  config.erase("name");
  config.erase("description");
  if (config.contains("run") && config["run"].is_object()) {
    config["run"].erase("seeds");
    config["run"].erase("output");
  }
  // Where the engine's model files lie on one machine, not a setting of the experiment.
  if (config.contains("env") && config["env"].is_object()) config["env"].erase("model_dir");
  std::map<std::string, Json> flat;
  Flatten(config, "", flat);
  return flat;
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double x = std::strtod(a.c_str() + i, &end_a);
      const double y = std::strtod(b.c_str() + j, &end_b);
      if (x != y) return x < y;
      i = static_cast<size_t>(end_a - a.c_str());
      j = static_cast<size_t>(end_b - b.c_str());
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

}  // namespace optionher::report
