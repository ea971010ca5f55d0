#include "ringside/annotations/xml.hpp"

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include <cctype>
#include <cstring>

#include "ringside/infra/on_demand.hpp"

namespace ringside::pipeline {

namespace {

// libxml2 is loaded on first use, not linked: it brings ICU and liblzma, and loading the three cost
// every command about 2 ms at start while most commands read no XML (docs/ingest.md, "Start-up").
// The declarations still come from libxml2's headers, so the signatures are checked at compile time.
struct LibXml2 {
  decltype(&::xmlReadMemory) read_memory = nullptr;
  decltype(&::xmlFreeDoc) free_doc = nullptr;
  decltype(&::xmlDocGetRootElement) root_element = nullptr;
  decltype(&::xmlSetStructuredErrorFunc) set_structured_error_func = nullptr;
  decltype(&::xmlHasProp) has_prop = nullptr;
  decltype(&::xmlGetProp) get_prop = nullptr;
  decltype(&::xmlNodeGetContent) node_get_content = nullptr;
  decltype(&::xmlGetLineNo) get_line_no = nullptr;
  xmlFreeFunc* free_func = nullptr;  // xmlFree is a variable holding the deallocator (globals.h)
  decltype(&::xmlSchemaNewMemParserCtxt) schema_new_mem_parser_ctxt = nullptr;
  decltype(&::xmlSchemaParse) schema_parse = nullptr;
  decltype(&::xmlSchemaFreeParserCtxt) schema_free_parser_ctxt = nullptr;
  decltype(&::xmlSchemaNewValidCtxt) schema_new_valid_ctxt = nullptr;
  decltype(&::xmlSchemaSetValidStructuredErrors) schema_set_valid_structured_errors = nullptr;
  decltype(&::xmlSchemaValidateDoc) schema_validate_doc = nullptr;
  decltype(&::xmlSchemaFreeValidCtxt) schema_free_valid_ctxt = nullptr;
  decltype(&::xmlSchemaFree) schema_free = nullptr;
  std::string error;  // why it could not be loaded; empty when loaded

  void free(void* p) const { (*free_func)(p); }
};

LibXml2 load_libxml2() {
  LibXml2 x;
  OnDemandLibrary lib = open_on_demand("libxml2.so.2", "Debian's libxml2, which reads the XML annotations");
  lib.resolve("xmlReadMemory", x.read_memory);
  lib.resolve("xmlFreeDoc", x.free_doc);
  lib.resolve("xmlDocGetRootElement", x.root_element);
  lib.resolve("xmlSetStructuredErrorFunc", x.set_structured_error_func);
  lib.resolve("xmlHasProp", x.has_prop);
  lib.resolve("xmlGetProp", x.get_prop);
  lib.resolve("xmlNodeGetContent", x.node_get_content);
  lib.resolve("xmlGetLineNo", x.get_line_no);
  lib.resolve("xmlFree", x.free_func);
  lib.resolve("xmlSchemaNewMemParserCtxt", x.schema_new_mem_parser_ctxt);
  lib.resolve("xmlSchemaParse", x.schema_parse);
  lib.resolve("xmlSchemaFreeParserCtxt", x.schema_free_parser_ctxt);
  lib.resolve("xmlSchemaNewValidCtxt", x.schema_new_valid_ctxt);
  lib.resolve("xmlSchemaSetValidStructuredErrors", x.schema_set_valid_structured_errors);
  lib.resolve("xmlSchemaValidateDoc", x.schema_validate_doc);
  lib.resolve("xmlSchemaFreeValidCtxt", x.schema_free_valid_ctxt);
  lib.resolve("xmlSchemaFree", x.schema_free);
  x.error = lib.error;
  return x;
}

// Loaded once per process, on the first document (thread-safe static initialisation).
const LibXml2& xml() {
  static const LibXml2 loaded = load_libxml2();
  return loaded;
}

}  // namespace


struct XmlErrorSink {
  const XmlDocument* doc;
  std::vector<Diagnostic>* out;
  const char* prefix;

  static void handle(void* ctx, xmlErrorPtr e) {
    auto* self = static_cast<XmlErrorSink*>(ctx);
    if (!e || e->level == XML_ERR_NONE) return;
    std::string msg = e->message ? e->message : "unknown XML error";
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    Diagnostic d;
    d.path = self->doc->path_;
    d.line = e->line;
    d.column = e->int2 > 0 ? e->int2 : 0;
    if (d.column == 0 && e->node) {
      auto* n = static_cast<xmlNode*>(e->node);
      if (n->type == XML_ELEMENT_NODE && n->name)
        d.column = self->doc->column_of(d.line, "<" + std::string(reinterpret_cast<const char*>(n->name)));
    }
    d.severity = e->level == XML_ERR_WARNING ? Severity::Warning : Severity::Error;
    d.message = std::string(self->prefix) + msg;
    self->out->push_back(std::move(d));
  }
};

namespace {

std::string kib(size_t bytes) { return std::to_string(bytes >> 10) + " KiB"; }

// The first place where the text breaks one of the limits of xml.hpp, as a finding; line 0 when none.
// A linear scan of the markup, before libxml2 sees it: libxml2 checks attributes for duplicates
// pairwise (10^5 attributes take most of a minute) and xs:unique compares every pair of its elements
// (10^5 duplicate <adjustment>s take 30 s), so counts are bounded here. Comments and processing
// instructions are skipped; a DOCTYPE is refused (annotation files have none, and its entities
// would multiply the text that xml_text() expands).
Diagnostic first_limit_breach(std::string_view t, const std::string& path) {
  int line = 1;
  size_t line_start = 0;
  auto advance_lines = [&](size_t from, size_t to) {
    for (size_t k = from; k < to; ++k)
      if (t[k] == '\n') { ++line; line_start = k + 1; }
  };
  auto finding = [&](size_t at, std::string message) {
    return Diagnostic{path, line, static_cast<int>(at - line_start) + 1, Severity::Error,
                      std::move(message) + " (the limit for an annotation file, docs/reliability.md)"};
  };
  std::string root;
  int elements = 0, depth = 0, unique = 0, max_elements = kMaxXmlElementsOtherwise;
  const XmlKindLimit* kind = nullptr;
  size_t text_start = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\n') { ++line; line_start = i + 1; continue; }
    if (t[i] != '<') continue;
    if (i - text_start > kMaxXmlValueBytes) {
      line = 1, line_start = 0;
      advance_lines(0, text_start);
      return finding(text_start, "a text longer than " + kib(kMaxXmlValueBytes));
    }
    auto skip_past = [&](std::string_view end) {
      const size_t e = t.find(end, i);
      const size_t stop = e == std::string_view::npos ? t.size() : e + end.size();
      advance_lines(i, stop);
      i = stop - 1;
      text_start = stop;
    };
    if (t.substr(i, 4) == "<!--") { skip_past("-->"); continue; }
    if (t.substr(i, 2) == "<?") { skip_past("?>"); continue; }
    if (t.substr(i, 9) == "<![CDATA[") {
      const size_t from = i;
      skip_past("]]>");
      if (i + 1 - from > kMaxXmlValueBytes + 12) {
        line = 1, line_start = 0;
        advance_lines(0, from);
        return finding(from, "a text longer than " + kib(kMaxXmlValueBytes));
      }
      continue;
    }
    if (t.substr(i, 2) == "<!")
      return finding(i, "a document type declaration: annotation files have none (its entities could multiply the text)");
    if (t.substr(i, 2) == "</") {
      --depth;
      skip_past(">");
      continue;
    }
    const size_t tag = i;
    const int tag_line = line;
    const size_t tag_line_start = line_start;
    auto at_tag = [&](std::string message) {
      line = tag_line, line_start = tag_line_start;
      return finding(tag, std::move(message));
    };
    size_t k = i + 1;
    while (k < t.size() && !std::isspace(static_cast<unsigned char>(t[k])) && t[k] != '/' && t[k] != '>') ++k;
    const std::string_view name = t.substr(i + 1, k - i - 1);
    if (++elements == 1) {
      root = std::string(name);
      kind = xml_kind_limit(root);
      if (kind) max_elements = kind->max_elements;
    }
    if (elements > max_elements)
      return at_tag("more than " + std::to_string(max_elements) + " elements in a <" + root + "> document");
    if (kind && !kind->unique_element.empty() && name == kind->unique_element && ++unique > kind->max_unique)
      return at_tag("more than " + std::to_string(kind->max_unique) + " <" + std::string(name) + "> elements in a <" + root +
                    "> document (its schema compares every pair)");
    if (depth + 1 > kMaxXmlDepth) return at_tag("elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
    int attributes = 0;
    char quote = 0;
    size_t value_start = 0;
    bool self_closing = false;
    for (; k < t.size(); ++k) {
      const char c = t[k];
      if (c == '\n') { ++line; line_start = k + 1; }
      if (quote) {
        if (c != quote) continue;
        quote = 0;
        if (k - value_start > kMaxXmlValueBytes) {
          line = tag_line, line_start = tag_line_start;
          advance_lines(tag, value_start);
          return finding(value_start, "an attribute value longer than " + kib(kMaxXmlValueBytes));
        }
        continue;
      }
      if (c == '"' || c == '\'') quote = c, value_start = k + 1;
      else if (c == '=') ++attributes;
      else if (c == '>') break;
      self_closing = c == '/';
    }
    if (attributes > kMaxXmlAttributes)
      return at_tag("an element with more than " + std::to_string(kMaxXmlAttributes) + " attributes");
    if (!self_closing) ++depth;
    i = k;
    text_start = k + 1;
  }
  return {path, 0, 0, Severity::Error, ""};
}

}  // namespace

const XmlKindLimit* xml_kind_limit(std::string_view root) {
  for (const auto& k : kXmlKindLimits)
    if (k.root == root) return &k;
  return nullptr;
}

XmlDocument XmlDocument::parse(std::string text, std::string path) {
  XmlDocument d;
  d.path_ = std::move(path);
  d.text_ = std::move(text);
  std::string_view all(d.text_);
  size_t start = 0;
  while (start <= all.size()) {
    size_t nl = all.find('\n', start);
    if (nl == std::string_view::npos) { d.lines_.push_back(all.substr(start)); break; }
    d.lines_.push_back(all.substr(start, nl - start));
    start = nl + 1;
  }
  if (d.text_.size() > kMaxXmlBytes) {
    d.findings_.push_back({d.path_, 0, 0, Severity::Error,
                           "is larger than the limit of " + std::to_string(kMaxXmlBytes >> 20) +
                               " MiB for an annotation file (docs/reliability.md)"});
    return d;
  }
  if (auto breach = first_limit_breach(d.text_, d.path_); breach.line > 0) {
    d.findings_.push_back(std::move(breach));
    return d;
  }
  if (!xml().error.empty()) {
    d.findings_.push_back({d.path_, 0, 0, Severity::Error, xml().error});
    return d;
  }
  XmlErrorSink sink{&d, &d.findings_, "XML: "};
  xml().set_structured_error_func(&sink, &XmlErrorSink::handle);
  // NONET: never fetch anything; no NOENT/DTDLOAD: no entity expansion or external DTDs.
  d.doc_ = xml().read_memory(d.text_.data(), static_cast<int>(d.text_.size()), d.path_.c_str(), nullptr,
                         XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOWARNING);
  xml().set_structured_error_func(nullptr, nullptr);
  if (!d.doc_ && d.findings_.empty())
    d.findings_.push_back({d.path_, 0, 0, Severity::Error, "XML: not a well-formed document"});
  return d;
}

XmlDocument::XmlDocument(XmlDocument&& o) noexcept
    : path_(std::move(o.path_)), text_(std::move(o.text_)), lines_(std::move(o.lines_)), doc_(o.doc_),
      findings_(std::move(o.findings_)) {
  o.doc_ = nullptr;
}

XmlDocument& XmlDocument::operator=(XmlDocument&& o) noexcept {
  if (this != &o) {
    if (doc_) xml().free_doc(doc_);
    path_ = std::move(o.path_);
    text_ = std::move(o.text_);
    lines_ = std::move(o.lines_);
    doc_ = o.doc_;
    findings_ = std::move(o.findings_);
    o.doc_ = nullptr;
  }
  return *this;
}

XmlDocument::~XmlDocument() {
  if (doc_) xml().free_doc(doc_);
}

xmlNode* XmlDocument::root() const { return doc_ ? xml().root_element(doc_) : nullptr; }

void XmlDocument::validate(std::string_view xsd, const char* schema_name, std::vector<Diagnostic>& out) const {
  if (!doc_) return;
  XmlErrorSink schema_sink{this, &out, "internal schema error: "};
  xml().set_structured_error_func(&schema_sink, &XmlErrorSink::handle);
  xmlSchemaParserCtxtPtr pc = xml().schema_new_mem_parser_ctxt(xsd.data(), static_cast<int>(xsd.size()));
  xmlSchemaPtr schema = pc ? xml().schema_parse(pc) : nullptr;
  xml().set_structured_error_func(nullptr, nullptr);
  if (pc) xml().schema_free_parser_ctxt(pc);
  if (!schema) {
    out.push_back({path_, 0, 0, Severity::Error, std::string("cannot load the built-in schema ") + schema_name});
    return;
  }
  xmlSchemaValidCtxtPtr vc = xml().schema_new_valid_ctxt(schema);
  const std::string prefix = std::string(schema_name) + ": ";
  XmlErrorSink sink{this, &out, prefix.c_str()};
  xml().schema_set_valid_structured_errors(vc, &XmlErrorSink::handle, &sink);
  xml().schema_validate_doc(vc, doc_);
  xml().schema_free_valid_ctxt(vc);
  xml().schema_free(schema);
}

int XmlDocument::column_of(int line, std::string_view needle) const {
  if (line <= 0 || line > static_cast<int>(lines_.size())) return 0;
  auto at = lines_[line - 1].find(needle);
  return at == std::string_view::npos ? 0 : static_cast<int>(at) + 1;
}

Diagnostic XmlDocument::at_line(int line, Severity s, std::string message, const char* attribute) const {
  Diagnostic d;
  d.path = path_;
  d.line = line;
  d.severity = s;
  d.message = std::move(message);
  if (attribute) {
    // An element written over several lines has the line of its tag's end: look back to the tag's
    // start for the attribute, and report its own line.
    const std::string needle = std::string(attribute) + "=";
    for (int l = line; l > 0 && l > line - 16 && l <= static_cast<int>(lines_.size()); --l) {
      if ((d.column = column_of(l, needle)) != 0) {
        d.line = l;
        break;
      }
      if (lines_[l - 1].find('<') != std::string_view::npos) break;
    }
  }
  if (d.column == 0 && line > 0 && line <= static_cast<int>(lines_.size())) {
    auto first = lines_[line - 1].find_first_not_of(" \t");
    d.column = first == std::string_view::npos ? 0 : static_cast<int>(first) + 1;
  }
  return d;
}

Diagnostic XmlDocument::at(const xmlNode* node, Severity s, std::string message, const char* attribute) const {
  Diagnostic d;
  d.path = path_;
  d.line = xml_line(node);
  d.severity = s;
  d.message = std::move(message);
  if (attribute) d.column = column_of(d.line, std::string(attribute) + "=");
  if (d.column == 0 && node && node->name) d.column = column_of(d.line, "<" + xml_name(node));
  return d;
}

std::string xml_name(const xmlNode* n) { return n && n->name ? reinterpret_cast<const char*>(n->name) : ""; }

bool xml_has(const xmlNode* n, const char* attribute) {
  return n && xml().has_prop(n, reinterpret_cast<const xmlChar*>(attribute)) != nullptr;
}

std::string xml_attr(const xmlNode* n, const char* attribute, const std::string& fallback) {
  if (!n) return fallback;
  xmlChar* v = xml().get_prop(n, reinterpret_cast<const xmlChar*>(attribute));
  if (!v) return fallback;
  std::string s(reinterpret_cast<const char*>(v));
  xml().free(v);
  return s;
}

std::string xml_text(const xmlNode* n) {
  if (!n) return "";
  xmlChar* v = xml().node_get_content(n);
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xml().free(v);
  size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<xmlNode*> xml_children(const xmlNode* n, const char* name) {
  std::vector<xmlNode*> out;
  if (!n) return out;
  for (xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && (!name || xml_name(c) == name)) out.push_back(c);
  return out;
}

int xml_line(const xmlNode* n) { return n ? static_cast<int>(xml().get_line_no(n)) : 0; }

}  // namespace ringside::pipeline
