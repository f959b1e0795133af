#include "reference/core/json_exact.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reference/core/input_error.hpp"

namespace gsm {

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

namespace {

// SAX handler building a JsonValue; nlohmann hands number_float its original text.
class ExactSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  JsonValue root;

  bool null() override { return put(JsonValue{}); }
  bool boolean(bool v) override { return put(leaf(JsonValue::Kind::boolean, v ? "true" : "false")); }
  bool number_integer(number_integer_t v) override { return put(leaf(JsonValue::Kind::number, std::to_string(v))); }
  bool number_unsigned(number_unsigned_t v) override { return put(leaf(JsonValue::Kind::number, std::to_string(v))); }
  bool number_float(number_float_t, const string_t& s) override { return put(leaf(JsonValue::Kind::number, s)); }
  bool string(string_t& s) override { return put(leaf(JsonValue::Kind::string, s)); }
  bool binary(binary_t&) override { return false; }
  bool start_object(std::size_t) override { return open(JsonValue::Kind::object); }
  bool key(string_t& k) override {
    pending_key_ = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JsonValue::Kind::array); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    // 406: a valid JSON number too large for a double; say which instead of calling the file not JSON.
    error = ex.id == 406 ? "number " + last_token + " is beyond double range" : ex.what();
    overflow = ex.id == 406;
    return false;
  }
  bool overflow = false;
  std::string error;

 private:
  static JsonValue leaf(JsonValue::Kind kind, std::string text) {
    JsonValue v;
    v.kind = kind;
    v.text = std::move(text);
    return v;
  }
  bool put(JsonValue v) {
    if (stack_.empty()) {
      root = std::move(v);
      return true;
    }
    JsonValue& parent = *stack_.back();
    if (parent.kind == JsonValue::Kind::array)
      parent.items.push_back(std::move(v));
    else
      parent.members.emplace_back(pending_key_, std::move(v));
    return true;
  }
  bool open(JsonValue::Kind kind) {
    JsonValue v;
    v.kind = kind;
    if (stack_.empty()) {
      root = std::move(v);
      stack_.push_back(&root);
      return true;
    }
    JsonValue& parent = *stack_.back();
    if (parent.kind == JsonValue::Kind::array) {
      parent.items.push_back(std::move(v));
      stack_.push_back(&parent.items.back());
    } else {
      parent.members.emplace_back(pending_key_, std::move(v));
      stack_.push_back(&parent.members.back().second);
    }
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<JsonValue*> stack_;  // pointers stay valid: a container only grows while it is the innermost open one
  std::string pending_key_;
};

}  // namespace

void check_json_depth(const std::string& text, const std::string& origin) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_json_depth)
        throw InputError(origin + ": JSON nested deeper than " + std::to_string(max_json_depth) + " levels (at byte " +
                         std::to_string(i) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

JsonValue parse_json_text(const std::string& text, const std::string& origin) {
  check_json_depth(text, origin);
  ExactSax sax;
  if (!nlohmann::json::sax_parse(text, &sax) || !sax.error.empty()) {
    if (sax.overflow) throw InputError(origin + ": " + sax.error);
    std::string why = sax.error.empty() ? "malformed" : sax.error;
    throw InputError(origin + ": not JSON (" + why + ")");
  }
  return std::move(sax.root);
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": cannot read file (no such regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return buffer.str();
}

JsonValue parse_json_file(const std::string& path) { return parse_json_text(read_text_file(path), path); }

}  // namespace gsm
