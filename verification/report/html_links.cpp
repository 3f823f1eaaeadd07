// Implementation of html_links.hpp: libxml2's htmlReadMemory, then a walk over the element tree.
#include "html_links.hpp"

#include <libxml/HTMLparser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <cctype>
#include <climits>
#include <memory>
#include <stdexcept>

namespace wcbsmpm::verification {
namespace {

struct XmlFree {
  void operator()(xmlChar* p) const { xmlFree(p); }
};

/// Pre-order: an element's attributes (in source order) before its children, i.e. document order.
void collect(xmlDoc* doc, const xmlNode* node, std::vector<std::string>& refs) {
  for (; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    for (const xmlAttr* a = node->properties; a != nullptr; a = a->next) {
      const std::string name = reinterpret_cast<const char*>(a->name);
      if (name != "src" && name != "href") continue;
      const std::unique_ptr<xmlChar, XmlFree> value(xmlNodeListGetString(doc, a->children, 1));
      refs.emplace_back(value ? reinterpret_cast<const char*>(value.get()) : "");
    }
    collect(doc, node->children, refs);
  }
}

}  // namespace

std::vector<std::string> html_references(const std::string& html) {
  std::vector<std::string> refs;
  if (html.empty()) return refs;
  if (html.size() > INT_MAX) throw std::runtime_error("html_references: page too large for libxml2");
  xmlInitParser();
  xmlResetLastError();
  // The report's pages are UTF-8; saying so keeps libxml2 from guessing another encoding.
  const std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      htmlReadMemory(html.data(), static_cast<int>(html.size()), nullptr, "UTF-8",
                     HTML_PARSE_NONET | HTML_PARSE_NOERROR | HTML_PARSE_NOWARNING),
      &xmlFreeDoc);
  if (doc == nullptr) {
    const xmlError* e = xmlGetLastError();
    throw std::runtime_error(std::string("html_references: libxml2 gave no document: ") +
                             (e != nullptr && e->message != nullptr ? e->message : "unknown error"));
  }
  collect(doc.get(), doc->children, refs);
  return refs;
}

bool is_external_reference(const std::string& r) {
  if (r.rfind("//", 0) == 0) return true;
  // A scheme: letters, digits, + - . before the first ':' that comes before any '/', '?' or '#'.
  for (std::size_t i = 0; i < r.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(r[i]);
    if (c == ':') return i > 0;
    if (!(std::isalnum(c) || c == '+' || c == '-' || c == '.')) return false;
  }
  return false;
}

}  // namespace wcbsmpm::verification
