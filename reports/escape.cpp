// Quoting of untrusted strings for HTML, Markdown, gnuplot, paths and terminals.
#include "reports/escape.hpp"

namespace fbvv::report {
namespace {

bool is_control(unsigned char c) {
  return c < 0x20 || c == 0x7f;
}

}  // namespace

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (unsigned char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      case '\n':
      case '\t':
        out += static_cast<char>(c);
        break;
      default:
        if (!is_control(c)) out += static_cast<char>(c);
    }
  }
  return out;
}

std::string markdown_escape(std::string_view s, bool at_block_start) {
  std::string out;
  out.reserve(s.size() + s.size() / 4);
  // Block syntax at the start of a paragraph: "- x", "+ x", "= x", "12. x", "3) x".
  std::size_t digits = 0;
  while (digits < s.size() && s[digits] >= '0' && s[digits] <= '9') ++digits;
  const std::size_t list_mark =
      (at_block_start && digits > 0 && digits < s.size() && (s[digits] == '.' || s[digits] == ')'))
          ? digits
          : std::string_view::npos;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '|':
        out += "&#124;";  // never a table cell separator, in any renderer
        break;
      case '`':
        out += "&#96;";  // never a code span
        break;
      default:
        if (is_control(c)) {
          out += ' ';
        } else if (c == '\\' || c == '*' || c == '_' || c == '[' || c == ']' || c == '~' ||
                   c == '$' || i == list_mark ||
                   (at_block_start && i == 0 && (c == '-' || c == '+' || c == '=' || c == '#'))) {
          // Emphasis, links (no '[' means no "](...)"), strike-through, math; and at the
          // start of a paragraph, the marks of lists and headings.
          out += '\\';
          out += static_cast<char>(c);
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out;
}

std::string gnuplot_string(std::string_view s) {
  std::string out = "'";
  for (unsigned char c : s) {
    if (c == '\'') {
      out += "'.\"'\".'";  // close, append a double-quoted quote, reopen
    } else if (c == '`') {
      out += "\xE2\x80\x98";  // U+2018 LEFT SINGLE QUOTATION MARK
    } else if (is_control(c)) {
      out += ' ';
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  return out;
}

std::string safe_file_stem(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 1);
  for (unsigned char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? static_cast<char>(c) : '_';
  }
  if (out.empty() || out.front() == '.' || out.front() == '-') out.insert(out.begin(), '_');
  return out;
}

std::string terminal_safe(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (unsigned char c : s) out += is_control(c) ? '?' : static_cast<char>(c);
  return out;
}

}  // namespace fbvv::report
