#include "core/json_text.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher {

namespace {

struct Position {
  int line = 1, column = 1;
};

Position PositionOf(const std::string& text, size_t offset) {
  Position p;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string Where(const std::string& source, const Position& p) {
  return fmt::format("{}:{}:{}", source, p.line, p.column);
}

// Walks text that nlohmann has already accepted, checking what its parser lets through: a key
// repeated within one object, and nesting deeper than kMaxJsonDepth. Knowing the text is valid
// JSON keeps this small.
class StructureCheck {
 public:
  StructureCheck(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  void Run(const std::string& path = "") {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;  // a UTF-8 byte order mark, which nlohmann skips
    SkipSpace();
    Value(path, 0);
  }

 private:
  void SkipSpace() {
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\n' || text_[i_] == '\r')) ++i_;
  }

  // A string token starting at i_ (a quote), decoded by nlohmann so "\u0065nv" equals "env".
  std::string String() {
    const size_t start = i_++;
    while (text_[i_] != '"') i_ += text_[i_] == '\\' ? 2 : 1;
    ++i_;
    return Json::parse(text_.substr(start, i_ - start)).get<std::string>();
  }

  void Value(const std::string& path, int depth) {
    const char c = text_[i_];
    if (c == '{' || c == '[') {
      if (depth >= kMaxJsonDepth) {
        throw UserError(fmt::format("{}: {}nested more than {} levels deep; a manifest needs only a few",
                                    Where(source_, PositionOf(text_, i_)), path.empty() ? "" : "'" + path + "' is ",
                                    kMaxJsonDepth));
      }
    }
    if (c == '{') {
      ++i_;
      std::map<std::string, size_t> seen;  // key -> offset of its first occurrence
      SkipSpace();
      while (text_[i_] != '}') {
        const size_t key_at = i_;
        const std::string key = String();
        const std::string key_path = path.empty() ? key : path + "." + key;
        const auto [it, fresh] = seen.emplace(key, key_at);
        if (!fresh) {
          const Position first = PositionOf(text_, it->second), again = PositionOf(text_, key_at);
          throw UserError(fmt::format("{}: '{}' is given twice in one object (at line {}, column {} and at line {}, "
                                      "column {}); the second would silently replace the first: keep one",
                                      Where(source_, again), key_path, first.line, first.column, again.line,
                                      again.column));
        }
        SkipSpace();
        ++i_;  // ':'
        SkipSpace();
        Value(key_path, depth + 1);
        SkipSpace();
        if (text_[i_] == ',') ++i_;
        SkipSpace();
      }
      ++i_;
    } else if (c == '[') {
      ++i_;
      SkipSpace();
      for (size_t index = 0; text_[i_] != ']'; ++index) {
        Value(fmt::format("{}[{}]", path, index), depth + 1);
        SkipSpace();
        if (text_[i_] == ',') ++i_;
        SkipSpace();
      }
      ++i_;
    } else if (c == '"') {
      String();
    } else {
      while (i_ < text_.size() && text_[i_] != ',' && text_[i_] != '}' && text_[i_] != ']' && text_[i_] != ' ' &&
             text_[i_] != '\n' && text_[i_] != '\t' && text_[i_] != '\r') {
        ++i_;
      }
    }
  }

  const std::string& text_;
  const std::string& source_;
  size_t i_ = 0;
};

// Parses with nlohmann; a syntax error comes back as nullopt with `syntax` set.
std::optional<Json> Parse(const std::string& text, const std::string& source, std::string* syntax) {
  const size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    throw UserError(Where(source, PositionOf(text, nul)) +
                    ": NUL byte: the text is damaged or not JSON (nothing may follow or interrupt the document)");
  }
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte after the offending token.
    const Position p = PositionOf(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    *syntax = fmt::format("{}: invalid JSON: {}", Where(source, p), colon == std::string::npos ? what : what.substr(colon + 2));
    return std::nullopt;
  } catch (const Json::out_of_range& e) {
    // The only range error of parsing: a number literal beyond a double's range.
    std::string what = e.what();
    const auto quote = what.find('\'');
    const std::string token = quote == std::string::npos ? "" : what.substr(quote + 1, what.rfind('\'') - quote - 1);
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    throw UserError(fmt::format("{}: number {} is too large (the largest is about 1.8e308)",
                                at == std::string::npos ? source : Where(source, PositionOf(text, at)), token));
  } catch (const Json::exception& e) {
    throw UserError(source + ": invalid JSON: " + e.what());
  }
}

}  // namespace

std::optional<Json> ParseJsonIfJson(const std::string& text, const std::string& source, const std::string& path) {
  std::string syntax;
  std::optional<Json> json = Parse(text, source, &syntax);
  if (json) StructureCheck(text, source).Run(path);
  return json;
}

Json ParseJsonText(const std::string& text, const std::string& source) {
  std::string syntax;
  std::optional<Json> json = Parse(text, source, &syntax);
  if (!json) throw UserError(syntax);
  StructureCheck(text, source).Run();
  return *std::move(json);
}

Json LoadJsonFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw UserError("cannot read '" + path + "': it is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read '" + path + "': no such file or not readable");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseJsonText(ss.str(), path);
}

}  // namespace optionher
