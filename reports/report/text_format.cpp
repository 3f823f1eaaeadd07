// Implementation of text_format.hpp.
#include "report/text_format.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <regex>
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

std::string without_repository_links(const std::string& markdown) {
  static const std::regex link(R"(\[([^\]]*)\]\([^)]*\))");
  static const std::regex tracker(R"(\s*\((issue|finding) [0-9]+\)|,? *(issue|finding) [0-9]+[;,]? *)");
  static const std::regex not_shipped(R"((README|docs/|verification/))");
  std::string s = std::regex_replace(markdown, link, "$1");
  s = std::regex_replace(s, tracker, " ");
  // Sentence by sentence: drop those that send the reader to a file of the repository.
  std::string out, sentence;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sentence += s[i];
    const bool end = i + 1 == s.size() || (s[i] == '.' && s[i + 1] == ' ');
    if (!end) continue;
    if (!std::regex_search(sentence, not_shipped)) out += sentence;
    sentence.clear();
  }
  static const std::regex spaces(R"( {2,})");
  out = std::regex_replace(out, spaces, " ");
  static const std::regex space_before(R"( ([.,;)]))");
  out = std::regex_replace(out, space_before, "$1");
  static const std::regex space_after(R"(\( +)");
  out = std::regex_replace(out, space_after, "(");
  while (!out.empty() && out.front() == ' ') out.erase(out.begin());
  return out;
}

std::string figure_markdown(const nlohmann::json& f) {
  if (!f.value("png", nlohmann::json()).is_string()) return "";
  const std::string title = md_text(f["title"].get<std::string>());
  std::string s = fmt::format("![{}]({})\n\n**{}.** {}", title, f["png"].get<std::string>(), title,
                              md_text(f.value("caption", std::string())));
  if (f.value("svg", nlohmann::json()).is_string()) s += fmt::format(" ([SVG]({}))", f["svg"].get<std::string>());
  return s + "\n";
}

}  // namespace wcbsmpm::report
