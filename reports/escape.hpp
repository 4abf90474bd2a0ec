// Quoting of untrusted strings (results may come from anyone) for every output the
// report writes: HTML, Markdown, gnuplot scripts, file names and the terminal.
#pragma once
#include <string>
#include <string_view>

namespace fbvv::report {

/// Text or attribute value for HTML: & < > " ' escaped, control characters removed.
std::string html_escape(std::string_view s);

/// Text inside a Markdown paragraph or table cell, shown literally: HTML-significant
/// characters, '|' and '`' as entities; '\\', '*', '_', '[', ']', '~', '$'
/// backslash-escaped; line breaks and control characters as spaces. With
/// at_block_start, also a leading "-", "+", "=", "#" or "12." (list, heading).
std::string markdown_escape(std::string_view s, bool at_block_start = false);

/// A gnuplot string *expression* whose value is s. gnuplot 5.4 performs backquote
/// (shell) substitution on whole command lines except inside single-quoted strings,
/// and its scanner cannot read two doubled quotes in a row (''''), so s is written as
/// single-quoted pieces that never contain a quote, joined by ."'". ; control
/// characters become spaces and backquotes become U+2018 (defence in depth).
std::string gnuplot_string(std::string_view s);

/// s reduced to [A-Za-z0-9._-] (other bytes become '_'), never empty, never "." or
/// "..", never starting with '.' or '-': usable as one path component.
std::string safe_file_stem(std::string_view s);

/// s for a terminal: control characters (escape sequences) shown as '?'.
std::string terminal_safe(std::string_view s);

}  // namespace fbvv::report
