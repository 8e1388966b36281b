// Strict JSON input for manifests, run folders and `--set` values.
//
// nlohmann's parser alone accepts things a manifest must not: a NUL byte ends its input (so
// anything after one is ignored), a key given twice keeps the last value, and a number too large
// for a double is an exception of its own. Everything here is a UserError (exit code 2) that
// names where the problem is.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace optionher {

using Json = nlohmann::json;

// Deepest nesting of objects and lists accepted (a manifest needs about 6).
constexpr int kMaxJsonDepth = 32;

// Parses `text`; `source` names it in messages ("m.json", "--set value"). Throws UserError
// "<source>:<line>:<col>: ..." on a syntax error, a NUL byte, a number that overflows, a key
// repeated in one object (naming its JSON path and both places) or nesting deeper than
// kMaxJsonDepth.
Json ParseJsonText(const std::string& text, const std::string& source);

// Like ParseJsonText, but returns nullopt when `text` is not JSON at all (a syntax error), so a
// caller can take it as a plain word; damage inside valid JSON still throws. JSON paths in its
// messages start at `path` (where the value goes, e.g. "algorithm" for `--set algorithm={...}`).
std::optional<Json> ParseJsonIfJson(const std::string& text, const std::string& source, const std::string& path = "");

// Reads and parses a file with ParseJsonText; UserError when it cannot be read.
Json LoadJsonFile(const std::string& path);

}  // namespace optionher
