// Manifest mutation test: a corpus of damaged manifests and `--set` overrides, each of which must
// be refused the way `optionher validate` refuses bad input — a UserError (exit code 2) whose
// message says what is wrong — and never crash or escape as another exception ("internal error",
// exit 1). A fuzz pass over byte-level damage of a valid manifest checks the "never" part on
// inputs nobody wrote by hand.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/cli/manifest_args.h"
#include "core/errors.h"
#include "core/manifest.h"
#include "core/rng.h"
#include "core/runner.h"
#include "tests/core/test_dir.h"

namespace optionher {
namespace {

// A valid manifest using the core tests' plugins, with a sweep of 2 variants × 2 horizons.
const std::string kBase = R"({
  "name": "base",
  "env": {"name": "test_line", "steps": 10},
  "algorithm": {"name": "test_walker", "horizon": 25},
  "wrappers": [{"name": "test_her", "k": 2}],
  "run": {"iterations": 3, "seeds": [0, 1]},
  "sweep": {
    "variants": [{"label": "A", "set": {"algorithm.options": 2}}, {"label": "B", "set": {"algorithm.lr": 0.1}}],
    "grid": {"algorithm.horizon": [25, 50]}
  }
})";

// What `optionher validate` does with a manifest file and --set overrides.
void Validate(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string path = std::filesystem::temp_directory_path() / ("optionher_mutation_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path, std::ios::binary) << text;
  const Json raw = LoadManifestWithOverrides(path, sets);
  ResolveManifest(raw);
  CheckCellsBuild(ExpandSweep(raw));
}

// "" when accepted; the UserError's message otherwise. Any other exception fails the test.
std::string Outcome(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    Validate(text, sets);
    return "";
  } catch (const UserError& e) {
    return std::string("refused: ") + e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a UserError (would be an internal error, exit 1): " << e.what() << "\ninput: " << text;
    return "crashed";
  }
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "'" << from << "' is not in the base manifest";
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

struct Case {
  std::string label;
  std::string text;
  std::vector<std::string> sets;
  std::string expected;  // part of the message
};

std::vector<Case> Corpus() {
  const std::string deep = std::string(40, '[') + "1" + std::string(40, ']');
  const std::string long_name(300, 'a');
  return {
      // Syntax and byte damage.
      {"empty file", "", {}, "invalid JSON"},
      {"truncated", kBase.substr(0, kBase.size() / 2), {}, "invalid JSON"},
      {"missing final brace", kBase.substr(0, kBase.rfind('}')), {}, "invalid JSON"},
      {"nul after the document", kBase + std::string(1, '\0') + "junk", {}, "NUL byte"},
      {"nul inside a string", Replace(kBase, "\"base\"", std::string("\"ba\0se\"", 7)), {}, "NUL byte"},
      {"bytes after the document", kBase + " {}", {}, "invalid JSON"},
      {"invalid utf-8", Replace(kBase, "\"base\"", "\"ba\xff\xfese\""), {}, "invalid JSON"},
      {"control character in a string", Replace(kBase, "\"base\"", "\"ba\nse\""), {}, "invalid JSON"},
      {"single quotes", Replace(kBase, "\"base\"", "'base'"), {}, "invalid JSON"},
      {"trailing comma", Replace(kBase, "\"seeds\": [0, 1]", "\"seeds\": [0, 1],"), {}, "invalid JSON"},
      {"comment", "// a manifest\n" + kBase, {}, "invalid JSON"},
      {"not an object", "[1, 2]", {}, "a manifest is a JSON object"},
      {"null document", "null", {}, "a manifest is a JSON object"},
      // Duplicates, at every level.
      {"duplicate top-level block", Replace(kBase, "\"run\":", "\"env\": {\"name\": \"test_line\"}, \"run\":"), {},
       "'env' is given twice"},
      {"duplicate run key", Replace(kBase, "\"iterations\": 3", "\"iterations\": 3, \"iterations\": 8"), {},
       "'run.iterations' is given twice"},
      {"duplicate wrapper parameter", Replace(kBase, "\"k\": 2", "\"k\": 2, \"k\": 4"), {},
       "'wrappers[0].k' is given twice"},
      {"duplicate variant set path", Replace(kBase, "{\"algorithm.options\": 2}", "{\"algorithm.options\": 2, \"algorithm.options\": 4}"),
       {}, "'sweep.variants[0].set.algorithm.options' is given twice"},
      {"duplicate grid path", Replace(kBase, "\"grid\": {", "\"grid\": {\"algorithm.horizon\": [1], "), {},
       "'sweep.grid.algorithm.horizon' is given twice"},
      {"duplicate in a --set value", kBase, {"algorithm={\"name\": \"test_walker\", \"name\": \"x\"}"},
       "'algorithm.name' is given twice"},
      // Numbers that overflow a double.
      {"overflow in run", Replace(kBase, "\"iterations\": 3", "\"iterations\": 1e309"), {}, "number 1e309 is too large"},
      {"overflow in a seed", Replace(kBase, "[0, 1]", "[0, -1e400]"), {}, "number -1e400 is too large"},
      {"overflow in a grid value", Replace(kBase, "[25, 50]", "[25, 1e999]"), {}, "too large"},
      {"overflow through --set", kBase, {"run.iterations=1e999"}, "number 1e999 is too large"},
      {"huge integer", Replace(kBase, "\"iterations\": 3", "\"iterations\": 99999999999999999999999"), {},
       "run.iterations"},
      {"fractional iterations", Replace(kBase, "\"iterations\": 3", "\"iterations\": 2.5"), {},
       "run.iterations: expected int"},
      // Deep nesting.
      {"deep value", Replace(kBase, "\"horizon\": 25}", "\"horizon\": " + deep + "}"), {}, "nested more than 32"},
      {"deep --set value", kBase, {"algorithm.lr=" + deep}, "nested more than 32"},
      // Wrong types inside sweep variants and the grid.
      {"variant set value of a wrong type", Replace(kBase, "{\"algorithm.options\": 2}", "{\"algorithm.options\": \"two\"}"),
       {}, "sweep cell 'A__horizon=25': algorithm.options: expected int"},
      {"variant set not an object", Replace(kBase, "{\"algorithm.options\": 2}", "[1]"), {},
       "sweep.variants[0].set: expected an object"},
      {"variant label a number", Replace(kBase, "\"label\": \"A\"", "\"label\": 7"), {}, "sweep.variants[0].label"},
      {"variant of a wrong type", Replace(kBase, "{\"label\": \"B\", \"set\": {\"algorithm.lr\": 0.1}}", "\"B\""), {},
       "sweep.variants[1]"},
      {"variant with an unknown key", Replace(kBase, "\"label\": \"B\",", "\"label\": \"B\", \"sets\": {},"), {},
       "sweep.variants[1].sets: unknown key"},
      {"variant sets an unknown path", Replace(kBase, "{\"algorithm.lr\": 0.1}", "{\"algorithm.rate\": 0.1}"), {},
       "algorithm.rate: unknown parameter"},
      {"grid values not a list", Replace(kBase, "[25, 50]", "25"), {}, "sweep.grid.algorithm.horizon"},
      {"grid value of a wrong type", Replace(kBase, "[25, 50]", "[25, \"fifty\"]"), {}, "algorithm.horizon"},
      {"grid value a nested list", Replace(kBase, "[25, 50]", "[[25]]"), {}, "algorithm.horizon"},
      {"grid value out of range", Replace(kBase, "[25, 50]", "[25, -50]"), {}, "out of range"},
      // Paths with empty components, and paths into the sweep block.
      {"empty grid key", Replace(kBase, "\"algorithm.horizon\": [25, 50]", "\"\": [1]"), {}, "empty parameter path"},
      {"trailing dot in a grid key", Replace(kBase, "\"algorithm.horizon\": [25, 50]", "\"algorithm.\": [1]"), {},
       "empty component"},
      {"leading dot in a grid key", Replace(kBase, "\"algorithm.horizon\": [25, 50]", "\".algorithm\": [1]"), {},
       "empty component"},
      {"doubled dot in a set path", Replace(kBase, "\"algorithm.lr\"", "\"algorithm..lr\""), {}, "empty component"},
      {"empty set path", Replace(kBase, "\"algorithm.lr\"", "\"\""), {}, "empty parameter path"},
      {"grid over the sweep block", Replace(kBase, "\"algorithm.horizon\": [25, 50]", "\"sweep.grid\": [{}]"), {},
       "cannot change the sweep block"},
      {"empty grid key through --set", kBase, {"sweep.grid={\"\": [1]}"}, "empty parameter path"},
      {"trailing dot in --set", kBase, {"algorithm.options.=4"}, "empty component"},
      {"leading dot in --set", kBase, {".algorithm=4"}, "empty component"},
      {"--set without a path", kBase, {"=4"}, "--set expects path=value"},
      {"--set without a value", kBase, {"algorithm.options"}, "--set expects path=value"},
      {"--set of a wrong type", kBase, {"algorithm.horizon=many"}, "algorithm.horizon: expected int"},
      {"--set of a word into a list", kBase, {"run.seeds=0,1"}, "run.seeds: expected int list"},
      {"--set duplicate seeds", kBase, {"run.seeds=[4,4]"}, "seed 4 is listed twice"},
      {"--set past the end of a list", kBase, {"wrappers.3.k=1"}, "past the end"},
      {"--set huge list index", kBase, {"wrappers.99999999999999999999.k=1"}, "past the end"},
      {"--set unknown list entry", kBase, {"wrappers.her.k=1"}, "no entry named 'her'"},
      {"--set below a number", kBase, {"run.iterations.x=1"}, "'iterations' is not an object"},
      {"--set an unknown top-level key", kBase, {"runs.iterations=1"}, "runs: unknown key"},
      // Hostile names.
      {"name with a slash", Replace(kBase, "\"base\"", "\"../etc\""), {}, "is not a valid name"},
      {"name with a space", Replace(kBase, "\"base\"", "\"my run\""), {}, "is not a valid name"},
      {"empty name", Replace(kBase, "\"base\"", "\"\""), {}, "is not a valid name"},
      {"name starting with a dot", Replace(kBase, "\"base\"", "\".hidden\""), {}, "is not a valid name"},
      {"name starting with a dash", Replace(kBase, "\"base\"", "\"-rf\""), {}, "is not a valid name"},
      {"name with a newline escape", Replace(kBase, "\"base\"", "\"a\\nb\""), {}, "is not a valid name"},
      {"300-character name", Replace(kBase, "\"base\"", "\"" + long_name + "\""), {}, "characters long"},
      {"300-character label", Replace(kBase, "\"label\": \"A\"", "\"label\": \"" + long_name + "\""), {},
       "characters long"},
      {"label with a slash", Replace(kBase, "\"label\": \"A\"", "\"label\": \"a/b\""), {}, "is not a valid name"},
      {"label naming the sweep record", Replace(kBase, "\"grid\": {\"algorithm.horizon\": [25, 50]}", "\"grid\": {}"),
       {"sweep.variants.0.label=sweep.json"}, "names a file of the sweep folder itself"},
      {"label naming the sweep lock", Replace(kBase, "\"label\": \"A\"", "\"label\": \"SWEEP.LOCK\""),
       {"sweep.grid={}"}, "names a file of the sweep folder itself"},
      {"labels that differ only in case", Replace(kBase, "\"label\": \"B\"", "\"label\": \"a\""), {},
       "duplicate variant label 'a'"},
      {"grid values that map to one folder", kBase, {"sweep.grid={\"algorithm.lr\": [\"a b\", \"a_b\"]}"},
       "would share one folder"},
      {"long grid value", kBase, {"sweep.grid={\"algorithm.lr\": [\"" + long_name + "\"]}"}, "characters long"},
  };
}

TEST(ManifestMutation, TheBaseManifestIsValid) { EXPECT_EQ(Outcome(kBase), ""); }

TEST(ManifestMutation, EveryMalformedCaseIsRefusedWithAMessage) {
  const auto corpus = Corpus();
  EXPECT_GE(corpus.size(), 60u);
  for (const Case& c : corpus) {
    const std::string outcome = Outcome(c.text, c.sets);
    EXPECT_NE(outcome.find("refused: "), std::string::npos) << c.label << " was accepted";
    EXPECT_NE(outcome.find(c.expected), std::string::npos) << c.label << ": " << outcome;
  }
}

// Byte-level damage nobody wrote by hand: every cut, and random flips, inserts and deletions.
// Some of it is still a valid manifest (a digit changed); what matters is that nothing crashes or
// escapes as an internal error.
TEST(ManifestMutation, RandomByteDamageIsAcceptedOrRefusedNeverACrash) {
  int refused = 0, total = 0;
  for (size_t cut = 0; cut < kBase.size(); cut += 3, ++total) {
    refused += Outcome(kBase.substr(0, cut)) != "";
  }
  EXPECT_EQ(refused, total) << "every cut of the manifest is invalid JSON";
  Rng rng(20261216);
  const std::string bytes = std::string("{}[]\",:.0123456789-+eE \n\t\\") + '\0' + "\xff" + "ntfalsu";
  for (int i = 0; i < 800; ++i) {
    std::string text = kBase;
    for (int edits = 1 + static_cast<int>(rng.UniformInt(0, 3)); edits > 0; --edits) {
      const size_t at = static_cast<size_t>(rng.UniformInt(0, static_cast<long long>(text.size())));
      const char byte = bytes[static_cast<size_t>(rng.UniformInt(0, static_cast<long long>(bytes.size())))];
      switch (rng.UniformInt(0, 3)) {
        case 0: text[std::min(at, text.size() - 1)] = byte; break;
        case 1: text.insert(at, 1, byte); break;
        default: text.erase(std::min(at, text.size() - 1), 1); break;
      }
    }
    const std::string outcome = Outcome(text);
    if (outcome == "crashed") break;
    EXPECT_TRUE(outcome.empty() || outcome.size() > std::string("refused: ").size()) << "refused without a message";
  }
}

}  // namespace
}  // namespace optionher
