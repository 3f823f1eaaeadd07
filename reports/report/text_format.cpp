// Implementation of text_format.hpp.
#include "report/text_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace wcbsmpm::report {

std::string num(double value, const char* spec) {
  return std::isfinite(value) ? fmt::format(fmt::runtime(spec), value) : "—";
}

double number_or_nan(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string num(const nlohmann::json& value, const char* spec) { return num(number_or_nan(value), spec); }

std::string bench_run_status(const nlohmann::json& cost_row) {
  if (cost_row.value("status", std::string("ok")) == "ok") return "ok";
  return fmt::format("failed at t = {} s: {}", num(cost_row["failed_at_s"], "{:.4g}"), cost_row.value("failure", std::string()));
}

std::string ms_interval_text(const nlohmann::json& cost_row) {
  const double low = number_or_nan(cost_row.value("ms_per_step_low", nlohmann::json()));
  const double high = number_or_nan(cost_row.value("ms_per_step_high", nlohmann::json()));
  if (!std::isfinite(low) || !std::isfinite(high)) return "";
  return num(low, "{:.4f}") + "–" + num(high, "{:.4f}");
}

std::string html_escape(const std::string& text) {
  std::string s;
  s.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      default: s += c;
    }
  }
  return s;
}

std::string inline_markdown_to_html(const std::string& text) {
  std::string s;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '`') {
      s += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && text.compare(i, 2, "**") == 0) {
      s += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else {
      s += html_escape(std::string(1, text[i]));
    }
  }
  if (code) s += "</code>";
  if (bold) s += "</strong>";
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

}  // namespace wcbsmpm::report
