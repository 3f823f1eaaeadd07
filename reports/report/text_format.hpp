// Small text helpers of the report writer: numbers with a dash for "none", Markdown escaping, HTML escaping.
#pragma once

#include "validation/markdown_text.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace wcbsmpm::report {

/// A number with the fmt spec (e.g. "{:.3f}"), "—" for NaN, null or a missing value.
std::string num(double value, const char* spec = "{:.3f}");
/// The same for a JSON value (null or non-number gives "—").
std::string num(const nlohmann::json& value, const char* spec = "{:.3f}");

/// value as a double, NaN if null or not a number.
double number_or_nan(const nlohmann::json& value);

/// &, <, >, " escaped for HTML text and attribute values.
std::string html_escape(const std::string& text);

/// md_text and md_cell (validation/markdown_text.hpp): plain text and table cells made safe for Markdown.
using validation::md_cell;
using validation::md_text;

/// A README bullet as the report may show it: Markdown kept, but links to files of the repository ([a](b) → a) and
/// sentences that point into files not shipped with the report (README, docs/, verification/) dropped, and internal
/// tracker references ("issue 15", "finding 12") removed.
std::string without_repository_links(const std::string& markdown);

/// A cost row's run, as the cost tables show it: "ok", or "failed at t = 1.11 s: particle left the box".
std::string bench_run_status(const nlohmann::json& cost_row);

/// A cost row's window interval of its median, "0.0821–0.0836" (ms, as the tables print ms/step), or "" when the
/// row has none (an older bench.csv, or no window).
std::string ms_interval_text(const nlohmann::json& cost_row);

/// A figure of the document ("figures" entry: stem, title, caption, png, svg) as Markdown: the PNG, then its title
/// and caption in one paragraph, with a link to the SVG where there is one; "" without a PNG.
std::string figure_markdown(const nlohmann::json& figure);

}  // namespace wcbsmpm::report
