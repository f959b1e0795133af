#pragma once
// A JSON tree that keeps every number as the text it was written in, so that 0.1 can be read as exactly 1/10.
#include <string>
#include <utility>
#include <vector>

namespace gsm {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  std::string text;  // number: its literal text; string: its value; boolean: "true"/"false"
  std::vector<JsonValue> items;                           // array
  std::vector<std::pair<std::string, JsonValue>> members;  // object, in file order

  const JsonValue* find(const std::string& key) const;
  bool is_number() const { return kind == Kind::number; }
  bool is_array() const { return kind == Kind::array; }
  bool is_object() const { return kind == Kind::object; }
  bool is_string() const { return kind == Kind::string; }
};

// Deeper nesting than any gsm document has (they use at most 6 levels) is refused before parsing, so a hostile
// file cannot exhaust the stack of a recursive reader or print a huge value in an error message.
constexpr int max_json_depth = 64;
// Throws InputError naming origin when text nests arrays and objects deeper than max_json_depth.
void check_json_depth(const std::string& text, const std::string& origin);

// The whole file as bytes; throws InputError naming the file when it is not a readable regular file.
std::string read_text_file(const std::string& path);
// Reads and parses a whole file; throws InputError naming the file when it is unreadable or not JSON.
JsonValue parse_json_file(const std::string& path);
JsonValue parse_json_text(const std::string& text, const std::string& origin);

}  // namespace gsm
