// OUT/index.html: the report document rendered as one self-contained page (inline CSS, figures beside it, no network).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace wcbsmpm::report {

/// The page; every number on it comes from document (metrics.json).
std::string render_html(const nlohmann::json& document);

}  // namespace wcbsmpm::report
