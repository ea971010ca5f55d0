// The limits XmlDocument::parse checks before libxml2 (xml.hpp, docs/reliability.md): each one at the
// limit passes the pre-scan, one beyond is refused at the line:col of what breaks it, naming the limit.
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "ringside/annotations/xml.hpp"

namespace {

using namespace ringside;
using pipeline::XmlDocument;

// The pre-scan's finding, or "" when the text reached libxml2 (which may still find it malformed).
std::string limit_finding(const std::string& text, int* line = nullptr, int* column = nullptr) {
  const auto doc = XmlDocument::parse(text, "in.xml");
  for (const auto& f : doc.parse_findings())
    if (f.message.find("docs/reliability.md") != std::string::npos) {
      if (line) *line = f.line;
      if (column) *column = f.column;
      return f.message;
    }
  return "";
}

std::string elements(const std::string& root, int n) {
  std::string s = "<?xml version=\"1.0\"?>\n<" + root + ">\n";
  for (int i = 1; i < n; ++i) s += "<e/>\n";
  return s + "</" + root + ">\n";
}

std::string nested(int depth) {
  std::string s = "<?xml version=\"1.0\"?>\n";
  for (int i = 0; i < depth; ++i) s += "<e>";
  for (int i = 0; i < depth; ++i) s += "</e>";
  return s + "\n";
}

}  // namespace

TEST(XmlLimits, ElementsPerKind) {
  for (const auto& k : pipeline::kXmlKindLimits) {
    const std::string root(k.root);
    EXPECT_EQ(limit_finding(elements(root, k.max_elements)), "") << root;
    int line = 0, column = 0;
    const auto f = limit_finding(elements(root, k.max_elements + 1), &line, &column);
    EXPECT_NE(f.find("more than " + std::to_string(k.max_elements) + " elements in a <" + root + ">"), std::string::npos) << f;
    EXPECT_EQ(line, k.max_elements + 2) << root;  // the first element beyond, on its own line
    EXPECT_EQ(column, 1);
  }
  EXPECT_NE(limit_finding(elements("boxers", pipeline::kMaxXmlElementsOtherwise + 1)), "");
  EXPECT_EQ(limit_finding(elements("boxers", pipeline::kMaxXmlElementsOtherwise)), "");
}

TEST(XmlLimits, ElementsAnXsUniqueRangesOver) {
  for (const auto& k : pipeline::kXmlKindLimits) {
    if (k.unique_element.empty()) continue;
    const auto doc = [&](int n) {
      std::string s = "<?xml version=\"1.0\"?>\n<" + std::string(k.root) + ">\n";
      for (int i = 0; i < n; ++i) s += "<" + std::string(k.unique_element) + "/>\n";
      return s + "</" + std::string(k.root) + ">\n";
    };
    EXPECT_EQ(limit_finding(doc(k.max_unique)), "") << k.root;
    int line = 0;
    const auto f = limit_finding(doc(k.max_unique + 1), &line);
    EXPECT_NE(f.find("more than " + std::to_string(k.max_unique) + " <" + std::string(k.unique_element) + "> elements"),
              std::string::npos) << f;
    EXPECT_EQ(line, k.max_unique + 3);
  }
}

TEST(XmlLimits, NestingDepth) {
  EXPECT_EQ(limit_finding(nested(pipeline::kMaxXmlDepth)), "");
  int line = 0, column = 0;
  const auto f = limit_finding(nested(pipeline::kMaxXmlDepth + 1), &line, &column);
  EXPECT_NE(f.find("nested more than 40 deep"), std::string::npos) << f;
  EXPECT_EQ(line, 2);
  EXPECT_EQ(column, 3 * pipeline::kMaxXmlDepth + 1);
}

TEST(XmlLimits, ValueAndTextLength) {
  const size_t n = pipeline::kMaxXmlValueBytes;
  const auto attribute = [](size_t len) { return "<?xml version=\"1.0\"?>\n<p\n  a='" + std::string(len, 'x') + "'/>\n"; };
  EXPECT_EQ(limit_finding(attribute(n)), "");
  int line = 0, column = 0;
  EXPECT_NE(limit_finding(attribute(n + 1), &line, &column).find("attribute value longer than 64 KiB"), std::string::npos);
  EXPECT_EQ(line, 3);
  EXPECT_EQ(column, 6);
  const auto text = [](size_t len) { return "<?xml version=\"1.0\"?>\n<p>\n<q>" + std::string(len, 'x') + "</q></p>\n"; };
  EXPECT_EQ(limit_finding(text(n)), "");
  EXPECT_NE(limit_finding(text(n + 1), &line, &column).find("text longer than 64 KiB"), std::string::npos);
  EXPECT_EQ(line, 3);
  EXPECT_EQ(column, 4);
  const auto cdata = [](size_t len) { return "<?xml version=\"1.0\"?>\n<p><![CDATA[" + std::string(len, 'x') + "]]></p>\n"; };
  EXPECT_EQ(limit_finding(cdata(n)), "");
  EXPECT_NE(limit_finding(cdata(n + 1)).find("text longer than 64 KiB"), std::string::npos);
  // Comments are not text the readers see (the file size bounds them).
  EXPECT_EQ(limit_finding("<?xml version=\"1.0\"?>\n<p><!--" + std::string(2 * n, 'x') + "--></p>\n"), "");
}

TEST(XmlLimits, DoctypeIsRefused) {
  int line = 0, column = 0;
  const auto f = limit_finding("<?xml version=\"1.0\"?>\n<!DOCTYPE p [<!ENTITY a \"b\">]>\n<p>&a;</p>\n", &line, &column);
  EXPECT_NE(f.find("document type declaration"), std::string::npos) << f;
  EXPECT_EQ(line, 2);
  EXPECT_EQ(column, 1);
}

TEST(XmlLimits, ShippedFilesAreFarBelowEveryLimit) {
  for (const char* rel : {"annotations/repertoire.xml", "assets_raw/takes.xml", "annotations/intention_tree.xml",
                          "annotations/tuning.xml", "annotations/profiles/boxer.xml"}) {
    std::ifstream in(std::string(RINGSIDE_SOURCE_DIR) + "/" + rel);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_FALSE(text.empty()) << rel;
    const auto doc = XmlDocument::parse(text, rel);
    EXPECT_TRUE(doc.parse_findings().empty()) << rel;
  }
}
