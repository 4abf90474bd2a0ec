// Hardened loading of TOML input files (see hardened_toml.hpp).
#include "toml_input/hardened_toml.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "common/error.hpp"

namespace fbvv::toml_input {

namespace {

std::string mebibytes(std::size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

/// Closes a file descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// toml11's messages start with "[error] "; the command line adds its own "error:".
std::string without_error_prefix(std::string text) {
  const std::string prefix = "[error] ";
  if (text.compare(0, prefix.size(), prefix) == 0) text.erase(0, prefix.size());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

/// Offset of the first byte that is not part of a well-formed UTF-8 sequence (no
/// overlong forms, surrogates or code points above U+10FFFF), or npos.
std::size_t first_invalid_utf8(std::string_view text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = b[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + len > n) return i;
    if (b[i + 1] < lo || b[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (b[i + k] < 0x80 || b[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace

std::string read_input_file(const std::filesystem::path& file, const std::string& what) {
  const std::string shown = file.string();
  auto fail = [&](const std::string& why) -> void {
    throw InputError(bounded_lines(shown, max_headline_chars) + ": cannot open " + what + ": " +
                     why);
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then rejects it.
  Fd in{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (in.fd < 0) {
    const int err = errno;
    if (err == ENOENT) fail("no such file");
    if (err == EISDIR) fail("it is a directory");
    fail(std::strerror(err));
  }
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) fail(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail("it is a directory");
  if (!S_ISREG(st.st_mode))
    fail("it is not a regular file (a FIFO, device or socket); give the path of a file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_file_bytes)
    fail("it is " + std::to_string(st.st_size) + " bytes; the limit is " +
         mebibytes(max_file_bytes));
  std::string bytes;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const ssize_t n = ::read(in.fd, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::strerror(errno));
    }
    if (n == 0) break;
    bytes.append(buffer.data(), static_cast<std::size_t>(n));
    if (bytes.size() > max_file_bytes)  // grew while being read
      fail("it is larger than the limit of " + mebibytes(max_file_bytes));
  }
  return bytes;
}

std::string bounded_lines(std::string_view message, std::size_t max_chars) {
  std::string out;
  out.reserve(std::min(message.size(), std::size_t{1} << 16));
  std::size_t start = 0;
  while (start <= message.size()) {
    std::size_t end = message.find('\n', start);
    const bool last = end == std::string_view::npos;
    if (last) end = message.size();
    std::string_view line = message.substr(start, end - start);
    if (line.size() > max_chars) {
      std::size_t cut = max_chars;
      // Back up over UTF-8 continuation bytes so a character is never split.
      while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
      out.append(line.substr(0, cut));
      out.append("...");
    } else {
      out.append(line);
    }
    if (last) break;
    out.push_back('\n');
    start = end + 1;
  }
  return out;
}

std::string bounded_message(std::string_view message) {
  const std::size_t nl = message.find('\n');
  std::string out = bounded_lines(message.substr(0, nl), max_headline_chars);
  if (nl != std::string_view::npos) {
    out.push_back('\n');
    out += bounded_lines(message.substr(nl + 1));
  }
  return out;
}

void check_toml_shape(std::string_view text, const std::string& origin) {
  if (text.size() > max_file_bytes)
    throw InputError(bounded_lines(origin, max_headline_chars) + ": the file is " +
                     std::to_string(text.size()) + " bytes; the limit is " +
                     mebibytes(max_file_bytes));
  // TOML is UTF-8 text; toml11 (3.7) reads out of bounds when it reports invalid
  // UTF-8 inside a literal string, so it never sees any.
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    const auto line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
    const std::size_t column =
        line_start == std::string_view::npos || bad == 0 ? bad + 1 : bad - line_start;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n');
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(bounded_lines(origin, max_headline_chars) + ":" + std::to_string(line) +
                     ": not valid UTF-8 (byte " + byte + " in column " + std::to_string(column) +
                     "); a TOML file is UTF-8 text");
  }
  // One frame per open container: the document's top level, an array or an inline
  // table. The nesting at any point is the number of frames (less the top level) plus
  // the components of the current table header and of the key being written in each
  // frame; toml11 recurses about once per level.
  struct Frame {
    char kind;           // 't' top level, '[' array, '{' inline table
    bool in_key;         // a key is being written (not its value)
    int key_components;  // dotted-key components so far (key being written or its value)
  };
  std::vector<Frame> frames{{'t', true, 0}};
  int header_components = 0;
  std::size_t line = 1;
  auto level = [&] {
    int n = header_components + static_cast<int>(frames.size()) - 1;
    for (const auto& f : frames) n += f.key_components > 0 ? f.key_components - 1 : 0;
    return n;
  };
  auto check = [&] {
    if (level() > max_nesting)
      throw InputError(bounded_lines(origin, max_headline_chars) + ":" + std::to_string(line) +
                       ": arrays, inline tables and dotted keys nest more than " +
                       std::to_string(max_nesting) +
                       " levels deep here (the limit of fbvv's TOML files)");
  };
  auto starts = [&](std::size_t i, const char* s) {
    return text.compare(i, std::strlen(s), s) == 0;
  };
  const std::size_t n = text.size();
  std::size_t i = 0;
  // Skips a string starting at text[i] (a quote), counting the lines it spans.
  auto skip_string = [&] {
    const char q = text[i];
    const bool basic = q == '"';
    const bool multi = starts(i, basic ? "\"\"\"" : "'''");
    i += multi ? 3 : 1;
    while (i < n) {
      const char c = text[i];
      if (basic && c == '\\') {
        if (i + 1 < n && text[i + 1] == '\n') ++line;
        i += 2;
        continue;
      }
      if (c == '\n') {
        ++line;
        if (!multi) return;  // unterminated: toml11 reports it
        ++i;
        continue;
      }
      if (c == q) {
        if (!multi) {
          ++i;
          return;
        }
        std::size_t run = 0;
        while (i + run < n && text[i + run] == q) ++run;
        if (run >= 3) {  // the delimiter, with up to two quotes of content before it
          i += std::min<std::size_t>(run, 5);
          return;
        }
        i += run;
        continue;
      }
      ++i;
    }
  };
  auto key_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  };
  while (i < n) {
    const char c = text[i];
    Frame& top = frames.back();
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '\n') {
      ++line;
      if (top.kind == 't') top = {'t', true, 0};
      ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      if (top.kind != '[' && top.in_key && top.key_components == 0) {
        top.key_components = 1;
        check();
      }
      skip_string();
      continue;
    }
    if (top.kind != '[' && top.in_key) {
      if (c == '}' && top.kind == '{') {  // {} or a trailing comma
        frames.pop_back();
        ++i;
        continue;
      }
      if (c == '[' && top.kind == 't' && top.key_components == 0) {
        // A table header [a.b] or [[a.b]]: its components nest every key below it.
        header_components = 0;
        ++i;
        if (i < n && text[i] == '[') ++i;
        int components = 1;
        while (i < n && text[i] != ']' && text[i] != '\n') {
          if (text[i] == '.') {
            ++components;
            header_components = components;
            check();
          }
          if (text[i] == '"' || text[i] == '\'') {
            skip_string();
            continue;
          }
          ++i;
        }
        header_components = components;
        check();
        continue;
      }
      if (c == '=') {
        top.in_key = false;
      } else if (c == '.') {
        ++top.key_components;
        check();
      } else if (key_char(c) && top.key_components == 0) {
        top.key_components = 1;
      }
      ++i;
      continue;
    }
    // A value (or an array, whose elements are all values).
    if (c == '[' || c == '{') {
      frames.push_back({c, c == '{', 0});
      check();
    } else if (c == ']' || c == '}') {
      if (frames.size() > 1) frames.pop_back();
    } else if (c == ',' && top.kind == '{') {
      top.in_key = true;
      top.key_components = 0;
    }
    ++i;
  }
}

void check_number_token(const std::string& token, bool is_float, double parsed_float,
                        const std::string& origin, const std::string& key,
                        const toml::detail::region_base* where) {
  std::string digits;
  for (const char c : token)
    if (c != '_') digits.push_back(c);
  errno = 0;
  bool out_of_range = false;
  if (is_float) {
    const double x = std::strtod(digits.c_str(), nullptr);
    out_of_range =
        (errno == ERANGE && (x == 0.0 || std::isinf(x))) || (!std::isnan(x) && x != parsed_float);
  } else {
    int base = 10;
    std::size_t skip = 0;
    if (digits.size() > 2 && digits[0] == '0' &&
        (digits[1] == 'x' || digits[1] == 'o' || digits[1] == 'b')) {
      base = digits[1] == 'x' ? 16 : digits[1] == 'o' ? 8 : 2;
      skip = 2;
    }
    (void)std::strtoll(digits.c_str() + skip, nullptr, base);
    out_of_range = errno == ERANGE;
  }
  if (!out_of_range) return;
  const std::string line = where != nullptr ? where->line_num() : "?";
  const std::string allowed =
      is_float ? "a float between about 2.2e-308 and 1.8e308 in magnitude (or 0, inf)"
               : "an integer between -9223372036854775808 and 9223372036854775807";
  throw InputError(bounded_message(origin + ":" + line + ": " + (key.empty() ? "" : key + ": ") +
                                   token + " is out of range; allowed: " + allowed));
}

void throw_syntax_error(const std::exception& e, const std::string& origin) {
  if (const auto* te = dynamic_cast<const toml::exception*>(&e))
    throw InputError(bounded_message(
        origin + ":" + std::to_string(te->location().line()) +
        ": TOML syntax error (not a valid TOML document): " + without_error_prefix(te->what())));
  throw InputError(
      bounded_message(origin + ": TOML syntax error (not a valid TOML document):\n" + e.what()));
}

}  // namespace fbvv::toml_input
