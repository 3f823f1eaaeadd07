// Implementation of xml_check.hpp with libxml2's xmlReadMemory.
#include "xml_check.hpp"

#include <libxml/globals.h>
#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <climits>
#include <memory>

namespace wcbsmpm::verification {
namespace {

/// Keeps libxml2's first error while in scope: the parser goes on after a fatal error, and the last
/// one (xmlGetLastError) is then usually "premature end of data" at the end of the file, not the cause.
class FirstError {
 public:
  FirstError() : handler_(xmlStructuredError), context_(xmlStructuredErrorContext) {
    // A generic lambda converts to the handler type of libxml2 2.9 (xmlError*) and 2.12+ (const xmlError*).
    xmlSetStructuredErrorFunc(this, [](void* self, auto* e) {
      auto& first = *static_cast<FirstError*>(self);
      if (first.seen || e == nullptr || e->level < XML_ERR_ERROR) return;  // warnings do not count
      first.seen = true;
      std::string message = e->message != nullptr ? e->message : "unknown error";
      while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
      first.text = "line " + std::to_string(e->line) + ": " + message;
    });
  }
  ~FirstError() { xmlSetStructuredErrorFunc(context_, handler_); }
  FirstError(const FirstError&) = delete;
  FirstError& operator=(const FirstError&) = delete;

  bool seen = false;
  std::string text;

 private:
  xmlStructuredErrorFunc handler_;
  void* context_;
};

}  // namespace

XmlCheck check_xml(const std::string& text) {
  XmlCheck r;
  if (text.size() > INT_MAX) {
    r.error = "document too large for libxml2";
    return r;
  }
  xmlInitParser();
  FirstError first;
  const std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), nullptr, nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      &xmlFreeDoc);
  // A namespace error (an unbound prefix) still yields a document, but a browser rejects such an SVG.
  if (doc == nullptr || first.seen) {
    r.error = first.seen ? first.text : "libxml2 gave no document";
    return r;
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) {
    r.error = "no document element";
    return r;
  }
  r.well_formed = true;
  const std::string local = reinterpret_cast<const char*>(root->name);
  r.root = root->ns != nullptr && root->ns->prefix != nullptr
               ? reinterpret_cast<const char*>(root->ns->prefix) + (":" + local)
               : local;
  return r;
}

}  // namespace wcbsmpm::verification
