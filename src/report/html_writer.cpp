// The report document as one self-contained HTML file (CSS inline, images as data: URIs), and
// the pieces both writers share: table text, base64 and SHA-256 (nettle), the atomic write.

#include <nettle/base64.h>
#include <nettle/sha2.h>

#include <array>
#include <cstdint>
#include <sstream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/report/document.hpp"

namespace bhadyn::report {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* kCss =
    R"(body{font-family:"DejaVu Sans",Verdana,sans-serif;max-width:1100px;margin:2em auto;
padding:0 1em;color:#222;font-size:14px}
h1{font-size:26px;margin-bottom:0.2em}h2{font-size:20px;border-bottom:2px solid #2a5d8f;
padding-bottom:3px;margin-top:2em}h3{font-size:15px;margin:1.2em 0 0.4em}
table{border-collapse:collapse;margin:0.5em 0 1em}th,td{border:1px solid #bbb;padding:2px 7px}
th{background:#e8eef5;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}
table.cover th{width:16em}pre{font-family:"DejaVu Sans Mono",monospace;font-size:12px;
background:#f6f6f6;padding:0.6em;overflow-x:auto}figure{margin:1em 0}img{max-width:100%}
figcaption{font-size:12px;color:#555}p.note{color:#555}p.warning{color:#9a5b00}
p.verdict{font-weight:bold}p.error{color:#b00020;font-weight:bold}nav li{margin:2px 0}
)";

const char* style_class(Paragraph::Style s) {
  switch (s) {
    case Paragraph::Style::kNote:
      return "note";
    case Paragraph::Style::kWarning:
      return "warning";
    case Paragraph::Style::kVerdict:
      return "verdict";
    case Paragraph::Style::kError:
      return "error";
    case Paragraph::Style::kBody:
      break;
  }
  return "body";
}

void write_table(std::ostringstream& os, const TableBlock& t) {
  if (!t.title.empty()) os << "<h3>" << escape(t.title) << "</h3>\n";
  os << "<table><thead><tr>";
  for (const std::string& h : t.header)
    os << "<th>" << escape(h) << "</th>";
  os << "</tr></thead><tbody>\n";
  for (const auto& row : t.rows) {
    os << "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      const bool numeric = i < t.numeric.size() && t.numeric[i];
      os << (numeric ? "<td class=\"n\">" : "<td>") << escape(row[i]) << "</td>";
    }
    os << "</tr>\n";
  }
  os << "</tbody></table>\n";
}

void write_block(std::ostringstream& os, const Block& block) {
  if (const auto* p = std::get_if<Paragraph>(&block)) {
    os << "<p class=\"" << style_class(p->style) << "\">" << escape(p->text) << "</p>\n";
  } else if (const auto* pre = std::get_if<Preformatted>(&block)) {
    os << "<pre>" << escape(pre->text) << "</pre>\n";
  } else if (const auto* t = std::get_if<TableBlock>(&block)) {
    write_table(os, *t);
  } else if (const auto* img = std::get_if<ImageBlock>(&block)) {
    os << "<figure><img alt=\"" << escape(img->caption) << "\" width=\"" << img->width
       << "\" height=\"" << img->height << "\" src=\"data:image/png;base64," << base64(img->png)
       << "\"><figcaption>" << escape(img->caption) << "</figcaption></figure>\n";
  }
}

}  // namespace

TableBlock table_block(const Table& table, units::UnitSystem system) {
  TableBlock out;
  out.title = table.title();
  const auto& columns = table.columns();
  std::vector<std::vector<std::string>> text;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string unit = table.unit_label(columns[i], system);
    out.header.push_back(unit.empty() ? columns[i].title : columns[i].title + " [" + unit + "]");
    text.push_back(table.column_text(i, system));
    bool numeric = !table.rows().empty();
    for (const auto& row : table.rows())
      numeric = numeric && std::holds_alternative<double>(row[i]);
    out.numeric.push_back(numeric || columns[i].integer);
  }
  for (std::size_t r = 0; r < table.rows().size(); ++r) {
    std::vector<std::string> row;
    for (std::size_t i = 0; i < columns.size(); ++i)
      row.push_back(r < text[i].size() ? text[i][r] : std::string());
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string base64(const std::string& bytes) {
  std::string out(BASE64_ENCODE_RAW_LENGTH(bytes.size()), '\0');
  base64_encode_raw(out.data(), bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  return out;
}

std::string sha256_hex(const std::string& bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
  sha256_digest(&ctx, digest.size(), digest.data());
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : digest) {
    out += hex[b >> 4];
    out += hex[b & 0xf];
  }
  return out;
}

std::string html_text(const Document& doc) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
     << escape(doc.title + " - " + doc.subtitle) << "</title>\n<style>" << kCss
     << "</style></head><body>\n";
  os << "<header><h1>" << escape(doc.title) << "</h1><p><b>" << escape(doc.subtitle)
     << "</b></p>\n<table class=\"cover\">\n";
  for (const auto& [key, value] : doc.cover)
    os << "<tr><th>" << escape(key) << "</th><td>" << escape(value) << "</td></tr>\n";
  os << "</table>\n";
  for (const Block& b : doc.cover_blocks)
    write_block(os, b);
  os << "</header>\n<nav><h2>Contents</h2><ol>\n";
  for (std::size_t i = 0; i < doc.sections.size(); ++i) {
    os << "<li><a href=\"#s" << i + 1 << "\">" << escape(doc.sections[i].title) << "</a></li>\n";
  }
  os << "</ol></nav>\n";
  for (std::size_t i = 0; i < doc.sections.size(); ++i) {
    const Section& s = doc.sections[i];
    os << "<section id=\"s" << i + 1 << "\"><h2>" << i + 1 << ". " << escape(s.title) << "</h2>\n";
    for (const Block& b : s.blocks)
      write_block(os, b);
    os << "</section>\n";
  }
  os << "<footer><p class=\"note\">" << escape(doc.footer) << "</p></footer>\n</body></html>\n";
  return os.str();
}

void write_document(const std::filesystem::path& path, const Document& doc, DocumentFormat format) {
  const std::string bytes = format == DocumentFormat::kHtml ? html_text(doc) : pdf_bytes(doc);
  io::write_file_atomic(path, bytes);
}

}  // namespace bhadyn::report
