// Text made safe to put into Markdown: the validation files (claims.md, grid_study.md) and the report carry strings
// from other solvers' run.json (solver, series, notes), which are data, never markup.
#pragma once

#include <string>

namespace wcbsmpm::validation {

/// Plain text (a claim's statement, a check's detail, a caption, a solver's name) made safe to put into Markdown: the
/// characters that would start markup (`\`, backtick, `[`, `]`, `<`, every `*`, and an `_` not inside a word) are
/// backslash-escaped, so "L*(T*)" renders as written, also inside bold, "*x*" is not emphasis, "<script>" is text and
/// "](javascript:" opens no link.
std::string md_text(const std::string& text);

/// A Markdown table cell: '|' and newlines escaped.
std::string md_cell(const std::string& text);

}  // namespace wcbsmpm::validation
