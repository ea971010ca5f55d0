// libxml2 behind a small interface: parse a file safely (no network, no entity expansion, no DTD
// loading), validate it against an XSD, and report every problem as a Diagnostic with path:line:col.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"

typedef struct _xmlDoc xmlDoc;
typedef struct _xmlNode xmlNode;

namespace ringside::pipeline {

// Limits on annotation XML (docs/reliability.md): the project's repertoire is ~0.1 MiB with a
// handful of attributes per element; anything near these is not an annotation file.
inline constexpr size_t kMaxXmlBytes = size_t(16) << 20;
inline constexpr int kMaxXmlAttributes = 256;
// Checked by a linear pre-scan before libxml2 sees the text, so that nothing it or the schemas do
// (xs:unique compares every pair of the elements it ranges over) can grow faster than these allow.
// Nesting: the intention tree is the deepest kind (two levels per condition; 16 conditions need 34).
inline constexpr int kMaxXmlDepth = 40;
// One attribute value or one run of text (the longest real one is the repertoire's 1.3 KB description).
inline constexpr size_t kMaxXmlValueBytes = size_t(64) << 10;
// Elements per document, by root element: the largest real file times a margin of about 20 or more
// (repertoire.xml has 998 elements, takes.xml 44, a profile at most ~20, the tree 30, the tuning 25).
// And the elements an xs:unique ranges over, which it compares pairwise (10,000 <take>s take 10 s):
// a profile's <adjustment>s (one per condition: 6) and a manifest's <take>s (5 in takes.xml).
struct XmlKindLimit {
  std::string_view root;
  int max_elements;
  std::string_view unique_element = {};  // the element an xs:unique of the schema ranges over
  int max_unique = 0;
};
inline constexpr XmlKindLimit kXmlKindLimits[] = {{"takes", 4000, "take", 1000},
                                                  {"repertoire", 20000},
                                                  {"profile", 256, "adjustment", 64},
                                                  {"intentionTree", 4096},
                                                  {"tuning", 256}};
inline constexpr int kMaxXmlElementsOtherwise = 20000;  // a root of no known kind (refused after the parse)
const XmlKindLimit* xml_kind_limit(std::string_view root);  // null: a root of no known kind

class XmlDocument {
 public:
  // Parses `text`; malformed XML, or XML over the limits above, gives findings (severity Error)
  // and a null root.
  static XmlDocument parse(std::string text, std::string path);
  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  ~XmlDocument();

  const std::string& path() const { return path_; }
  xmlNode* root() const;
  const std::vector<Diagnostic>& parse_findings() const { return findings_; }

  // Validates against an XSD given as text; appends one finding per violation.
  void validate(std::string_view xsd, const char* schema_name, std::vector<Diagnostic>& out) const;

  // A finding at `node` (its line; the column of `attribute="` or `<name` on that line).
  Diagnostic at(const xmlNode* node, Severity s, std::string message, const char* attribute = nullptr) const;
  // A finding on a line (the column of `attribute="`, else of the line's first character).
  Diagnostic at_line(int line, Severity s, std::string message, const char* attribute = nullptr) const;

 private:
  XmlDocument() = default;
  std::string path_, text_;
  std::vector<std::string_view> lines_;
  xmlDoc* doc_ = nullptr;
  std::vector<Diagnostic> findings_;
  int column_of(int line, std::string_view needle) const;
  friend struct XmlErrorSink;
};

// Node helpers.
std::string xml_name(const xmlNode* n);
bool xml_has(const xmlNode* n, const char* attribute);
std::string xml_attr(const xmlNode* n, const char* attribute, const std::string& fallback = "");
std::string xml_text(const xmlNode* n);
std::vector<xmlNode*> xml_children(const xmlNode* n, const char* name = nullptr);
int xml_line(const xmlNode* n);

}  // namespace ringside::pipeline
