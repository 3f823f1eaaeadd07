// XML well-formedness check for the SVG figures: a thin wrapper over libxml2's parser.
#pragma once

#include <string>

namespace wcbsmpm::verification {

struct XmlCheck {
  bool well_formed = false;
  std::string root;   ///< name of the document element ("" if none)
  std::string error;  ///< libxml2's message for the first error, with its line
};

/// Checks that text is one well-formed, namespace-well-formed XML document by parsing it with
/// libxml2 (no network, the DOCTYPE's external subset is not loaded, nothing is validated).
XmlCheck check_xml(const std::string& text);

}  // namespace wcbsmpm::verification
