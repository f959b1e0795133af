#pragma once
// A small XML well-formedness check for the SVG and JUnit reports the CLI writes.
#include <regex>
#include <string>
#include <vector>

namespace gsm::testing {

// Well-formed XML, checked by hand: every tag closed in order, attributes quoted, one root element.
inline bool well_formed_xml(const std::string& text, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return why = "unterminated tag", false;
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.rfind("?", 0) == 0 || tag.rfind("!", 0) == 0) continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return why = "mismatched </" + tag.substr(1) + ">", false;
      open.pop_back();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    if (self_closing) tag.pop_back();
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n"));
    const std::string rest = tag.substr(name.size());
    if (!std::regex_match(rest, std::regex(R"((\s+[A-Za-z_:][-A-Za-z0-9_:.]*="[^"<]*")*\s*)")))
      return why = "bad attributes in <" + name + ">", false;
    if (open.empty()) ++roots;
    if (!self_closing) open.push_back(name);
  }
  if (!open.empty()) return why = "unclosed <" + open.back() + ">", false;
  if (roots != 1) return why = std::to_string(roots) + " root elements", false;
  return true;
}

}  // namespace gsm::testing
