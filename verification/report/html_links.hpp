// The src and href references of an HTML page (libxml2's HTML parser), and which of them leave the folder.
#pragma once

#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// Values of every src and href attribute of every element, in document order, as libxml2's HTML
/// parser reads them (names case-insensitive, any quoting, entity and character references decoded;
/// text in comments and scripts is not an attribute). \throws std::runtime_error if libxml2 gives no
/// document for a non-empty page.
std::vector<std::string> html_references(const std::string& html);

/// True for a reference that would leave the folder: a scheme ("http:", "file:", "data:" …)
/// or a network path ("//host"); "#anchor" and relative paths are local.
bool is_external_reference(const std::string& reference);

}  // namespace wcbsmpm::verification
