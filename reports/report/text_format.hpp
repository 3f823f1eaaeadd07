// Small text helpers of the report writers: numbers with a dash for "none", HTML escaping, inline Markdown.
#pragma once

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

/// Inline Markdown of the README (`code`, **bold**) to HTML; everything else escaped.
std::string inline_markdown_to_html(const std::string& text);

/// A cost row's run, as the cost tables show it: "ok", or "failed at t = 1.11 s: particle left the box".
std::string bench_run_status(const nlohmann::json& cost_row);

/// A cost row's window interval of its median, "0.0821–0.0836" (ms, as the tables print ms/step), or "" when the
/// row has none (an older bench.csv, or no window).
std::string ms_interval_text(const nlohmann::json& cost_row);

/// A Markdown table cell: '|' and newlines escaped.
std::string md_cell(const std::string& text);

}  // namespace wcbsmpm::report
