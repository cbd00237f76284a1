#pragma once
// The report document (`bhadyn report`, the GUI's "Export report"): a cover, sections of
// paragraphs, tables, preformatted text and images, built once (publish/report_builder.hpp) and
// written by two writers: one self-contained HTML file and an A4 PDF (cairo). The document holds
// display text only (numbers already formatted in the report's unit system), so both writers show
// the same characters.

#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

// A paragraph; the style sets its colour and weight in both writers.
struct Paragraph {
  enum class Style { kBody, kNote, kWarning, kVerdict, kError };
  std::string text;
  Style style = Style::kBody;
};

// Text as the terminal command prints it (fixed-width font, lines kept).
struct Preformatted {
  std::string text;
};

// A table of display text: the header carries the units ("OD [in]").
struct TableBlock {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> numeric;  // per column: right-aligned numbers
};

// A PNG image (the bytes of the file) and its caption.
struct ImageBlock {
  std::string caption;
  std::string png;  // PNG file bytes
  int width = 0;    // [px]
  int height = 0;   // [px]
};

using Block = std::variant<Paragraph, Preformatted, TableBlock, ImageBlock>;

struct Section {
  std::string title;
  std::vector<Block> blocks;
  bool new_page = true;  // the PDF starts the section on a new page
};

struct Document {
  std::string title;     // "Drillstring dynamics report"
  std::string subtitle;  // the case's name
  // The cover's facts, in order: ("Well", "..."), ("Case file hash (SHA-256)", "...").
  std::vector<std::pair<std::string, std::string>> cover;
  std::vector<Block> cover_blocks;  // below the facts (the BHA schematic)
  std::vector<Section> sections;
  std::string footer;  // left of the page number: "bhadyn 0.1.0 - CASE"
};

// The table's display text in a unit system: header "Title [unit]", cells as Table::column_text.
TableBlock table_block(const Table& table, units::UnitSystem system);

// One self-contained HTML file: CSS inline, images as base64 data: URIs.
std::string html_text(const Document& doc);
// PDF bytes: A4 pages, text in DejaVu Sans (selectable), page numbers, a table of contents with
// page numbers, tables broken across pages with the header repeated. Throws std::runtime_error
// when cairo fails (the status name in the message).
std::string pdf_bytes(const Document& doc);

enum class DocumentFormat { kHtml, kPdf };
// Writes the document atomically (temporary file renamed over the target).
void write_document(const std::filesystem::path& path, const Document& doc, DocumentFormat format);

// Base64 (RFC 4648, padded) and SHA-256 (hex, lower case), both through nettle.
std::string base64(const std::string& bytes);
std::string sha256_hex(const std::string& bytes);

}  // namespace bhadyn::report
