// Implementation of markdown_text.hpp.
#include "validation/markdown_text.hpp"

#include <cctype>

namespace wcbsmpm::validation {

std::string md_text(const std::string& text) {
  std::string s;
  s.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    auto word = [&](std::size_t j) { return j < text.size() && std::isalnum(static_cast<unsigned char>(text[j])) != 0; };
    // An '_' inside a word (u_num) can neither open nor close emphasis; a '*' can (L*(T*) inside **…**).
    const bool inner_underscore = c == '_' && i > 0 && word(i - 1) && word(i + 1);
    if (c == '\\' || c == '`' || c == '[' || c == ']' || c == '<' || c == '*' || (c == '_' && !inner_underscore))
      s += '\\';
    s += c;
  }
  return s;
}

std::string md_cell(const std::string& text) {
  std::string s;
  for (const char c : text) {
    if (c == '|') s += "\\|";
    else if (c == '\n') s += ' ';
    else s += c;
  }
  return s;
}

}  // namespace wcbsmpm::validation
