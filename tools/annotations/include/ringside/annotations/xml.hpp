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
