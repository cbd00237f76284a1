// The report document's writers (report/document.hpp; docs/validation.md, "Report"): a long
// table breaks across PDF pages with its header repeated on each, the contents give each
// section's page, the HTML escapes text and holds the same cells; SHA-256 and base64 (nettle)
// against their standards' test vectors.

#include "bhadyn/report/document.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace bhadyn::report {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " > /dev/null 2>&1").c_str()) == 0;
}

std::string shell(const std::string& cmd) {
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0)
    out.append(buf, n);
  pclose(pipe);
  return out;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1))
    ++n;
  return n;
}

Document long_table_document(int rows) {
  Document doc;
  doc.title = "Test report";
  doc.subtitle = "Writers <&> test";
  doc.cover = {{"Case", "unit test"}};
  doc.footer = "bhadyn test";
  Section first{"Short section", {Paragraph{"Body text.", Paragraph::Style::kBody}}, true};
  TableBlock t;
  t.title = "Stations";
  t.header = {"Station", "MD [ft]", "Note"};
  t.numeric = {true, true, false};
  for (int i = 0; i < rows; ++i)
    t.rows.push_back({std::to_string(i + 1), std::to_string(100 * (i + 1)) + ".5", "row"});
  Section second{"Long table", {t}, true};
  Section third{"After the table", {Preformatted{"line 1\nline 2"}}, true};
  doc.sections = {first, second, third};
  return doc;
}

TEST(ReportDocument, LongTableBreaksWithItsHeaderOnEveryPage) {
  if (!have("pdftotext")) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  const Document doc = long_table_document(150);
  const fs::path pdf = fs::temp_directory_path() / "bhadyn_document_test.pdf";
  write_document(pdf, doc, DocumentFormat::kPdf);
  const std::string text = shell("pdftotext -layout " + pdf.string() + " -");
  // 150 rows of 12.4 pt on pages of 724 pt: 3 pages of table, each with the header.
  EXPECT_EQ(count(text, "MD [ft]"), 3);
  EXPECT_EQ(count(text, "Stations (continued)"), 2);
  EXPECT_NE(text.find("15000.5"), std::string::npos) << "the last row";
  // Cover, contents, short section, 3 table pages, the last section: "Page 1 of 7".
  const int pages = count(text, "\f");
  EXPECT_NE(text.find("Page 1 of " + std::to_string(pages)), std::string::npos);
  EXPECT_NE(text.find("Page " + std::to_string(pages) + " of " + std::to_string(pages)),
            std::string::npos);
  // The contents: the last section starts on the last page.
  EXPECT_NE(text.find("3. After the table"), std::string::npos);
  const std::size_t toc = text.find("Contents");
  const std::size_t entry = text.find("3. After the table", toc);
  const std::size_t eol = text.find('\n', entry);
  const std::string line = text.substr(entry, eol - entry);
  EXPECT_EQ(line.substr(line.find_last_of(' ') + 1), std::to_string(pages)) << line;
}

TEST(ReportDocument, HtmlEscapesAndHoldsTheCells) {
  const std::string html = html_text(long_table_document(3));
  EXPECT_NE(html.find("Writers &lt;&amp;&gt; test"), std::string::npos);
  EXPECT_EQ(html.find("Writers <&>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"n\">300.5</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>MD [ft]</th>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#s3\">After the table</a>"), std::string::npos);
}

TEST(ReportDocument, TableBlockCarriesUnits) {
  Table t("Lengths");
  Column length;
  length.title = "Length";
  length.json_key = "length_m";
  length.dimension = units::Dimension::kLength;
  Column name;
  name.title = "Name";
  name.json_key = "name";
  t.add_column(length);
  t.add_column(name);
  t.add_row({0.3048, std::string("one foot")});
  const TableBlock b = table_block(t, units::UnitSystem::kOilfield);
  ASSERT_EQ(b.header.size(), 2u);
  EXPECT_EQ(b.header[0], "Length [ft]");
  EXPECT_EQ(b.header[1], "Name");
  EXPECT_EQ(b.rows.at(0).at(0), t.column_text(0, units::UnitSystem::kOilfield).at(0));
  EXPECT_EQ(b.rows.at(0).at(0), "1.000");  // 0.3048 m is 1 ft, 4 significant digits
  EXPECT_TRUE(b.numeric[0]);
  EXPECT_FALSE(b.numeric[1]);
}

// FIPS 180-2 appendix B.1 ("abc") and RFC 4648 section 10 ("foobar").
TEST(ReportDocument, DigestAndBase64TestVectors) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("f"), "Zg==");
}

TEST(ReportDocument, UnwritableTargetThrowsNamingIt) {
  const Document doc = long_table_document(2);
  try {
    write_document("/no-such-folder/r.html", doc, DocumentFormat::kHtml);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/no-such-folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhadyn::report
