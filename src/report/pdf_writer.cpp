// The report document as an A4 PDF through cairo's PDF surface. Text is cairo text in DejaVu Sans
// (selectable; DejaVu Sans Mono for the terminal text), every page has a footer with its number,
// and the contents list each section's page. The layout runs twice: the first pass finds the page
// of every section and the page count, the second draws with them. Tables break across pages with
// their header repeated; long terminal text breaks between lines.

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bhadyn/report/document.hpp"

namespace bhadyn::report {

namespace {

constexpr double kPageWidth = 595.276;                         // [pt] A4
constexpr double kPageHeight = 841.890;                        // [pt] A4
constexpr double kMarginX = 50.0;                              // [pt]
constexpr double kMarginTop = 54.0;                            // [pt]
constexpr double kMarginBottom = 64.0;                         // [pt] room for the footer
constexpr double kContentWidth = kPageWidth - 2.0 * kMarginX;  // [pt]
constexpr double kBodySize = 10.0;                             // [pt] body text
constexpr int kTocEntriesPerPage = 40;
const char* kSans = "DejaVu Sans";
const char* kMono = "DejaVu Sans Mono";

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct PngReader {
  const std::string* bytes;
  std::size_t offset = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<PngReader*>(closure);
  if (r->offset + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->offset, length);
  r->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("PDF report: ") + what + ": " +
                             cairo_status_to_string(status));
  }
}

// One layout pass over the document on a cairo PDF surface.
class Layout {
 public:
  Layout(const Document& doc, std::string& out, std::vector<int> section_pages, int page_count)
      : doc_(doc), known_pages_(std::move(section_pages)), page_count_(page_count) {
    surface_ = cairo_pdf_surface_create_for_stream(append_bytes, &out, kPageWidth, kPageHeight);
    check(cairo_surface_status(surface_), "cannot create the PDF surface");
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE,
                                   (doc.title + " - " + doc.subtitle).c_str());
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, doc.footer.c_str());
    cr_ = cairo_create(surface_);
    y_ = kMarginTop;
  }
  ~Layout() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Layout(const Layout&) = delete;
  Layout& operator=(const Layout&) = delete;

  void run() {
    cover();
    contents();
    for (std::size_t i = 0; i < doc_.sections.size(); ++i)
      section(i);
    finish_page();
    cairo_surface_finish(surface_);
    check(cairo_surface_status(surface_), "cannot write the PDF");
  }

  const std::vector<int>& section_pages() const { return section_pages_; }
  int pages() const { return page_; }

 private:
  void font(const char* face, double size, bool bold = false) {
    cairo_select_font_face(cr_, face, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
  }
  double width_of(const std::string& s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  void text_at(double x, double y, const std::string& s) {
    cairo_move_to(cr_, x, y);
    cairo_show_text(cr_, s.c_str());
  }
  void colour(double r, double g, double b) { cairo_set_source_rgb(cr_, r, g, b); }

  void finish_page() {
    font(kSans, 8.0);
    colour(0.4, 0.4, 0.4);
    text_at(kMarginX, kPageHeight - 30.0, doc_.footer);
    std::string number = "Page " + std::to_string(page_);
    if (page_count_ > 0) number += " of " + std::to_string(page_count_);
    text_at(kPageWidth - kMarginX - width_of(number), kPageHeight - 30.0, number);
    cairo_show_page(cr_);
    ++page_;
    y_ = kMarginTop;
  }
  double bottom() const { return kPageHeight - kMarginBottom; }
  // Starts a new page unless `height` still fits below the cursor.
  void need(double height) {
    if (y_ + height > bottom() && y_ > kMarginTop + 1.0) finish_page();
  }

  // Words wrapped to the content width, one line at a time.
  void paragraph(const std::string& text, double size, bool bold = false, double indent = 0.0) {
    font(kSans, size, bold);
    const double line = size * 1.35;
    std::vector<std::string> words;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find(' ', start);
      if (end == std::string::npos) end = text.size();
      if (end > start) words.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    std::string current;
    const auto flush = [&] {
      need(line);
      text_at(kMarginX + indent, y_ + size, current);
      y_ += line;
      current.clear();
    };
    for (const std::string& w : words) {
      const std::string candidate = current.empty() ? w : current + " " + w;
      if (!current.empty() && width_of(candidate) > kContentWidth - indent) {
        flush();
        current = w;
      } else {
        current = candidate;
      }
    }
    if (!current.empty()) flush();
    y_ += size * 0.5;
  }

  void styled_paragraph(const Paragraph& p) {
    switch (p.style) {
      case Paragraph::Style::kNote:
        colour(0.33, 0.33, 0.33);
        break;
      case Paragraph::Style::kWarning:
        colour(0.6, 0.36, 0.0);
        break;
      case Paragraph::Style::kError:
        colour(0.7, 0.0, 0.12);
        break;
      default:
        colour(0.1, 0.1, 0.1);
    }
    const bool bold = p.style == Paragraph::Style::kVerdict || p.style == Paragraph::Style::kError;
    paragraph(p.text, kBodySize, bold);
    colour(0.1, 0.1, 0.1);
  }

  void preformatted(const Preformatted& p) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < p.text.size()) {
      std::size_t end = p.text.find('\n', start);
      if (end == std::string::npos) end = p.text.size();
      lines.push_back(p.text.substr(start, end - start));
      start = end + 1;
    }
    // The widest line sets the size (7.5 pt down to 4.5 pt); a line still too wide is cut into
    // pieces of the width.
    double size = 7.5;
    font(kMono, size);
    double widest = 0.0;
    for (const std::string& l : lines)
      widest = std::max(widest, width_of(l));
    if (widest > kContentWidth) size = std::max(4.5, size * kContentWidth / widest);
    font(kMono, size);
    const double per_char = std::max(width_of("0"), 0.1);
    const auto max_chars = static_cast<std::size_t>(kContentWidth / per_char);
    colour(0.1, 0.1, 0.1);
    for (const std::string& l : lines) {
      for (std::size_t at = 0; at == 0 || at < l.size(); at += max_chars) {
        need(size * 1.3);
        text_at(kMarginX, y_ + size, l.substr(at, max_chars));
        y_ += size * 1.3;
        if (l.size() <= max_chars) break;
      }
    }
    y_ += 6.0;
  }

  void table_header(const TableBlock& t, const std::vector<double>& widths, double size,
                    double row) {
    bool any = false;
    for (const std::string& h : t.header)
      any = any || !h.empty();
    if (!any) return;  // the cover's facts: no header row
    colour(0.91, 0.93, 0.96);
    cairo_rectangle(cr_, kMarginX, y_, kContentWidth, row);
    cairo_fill(cr_);
    colour(0.1, 0.1, 0.1);
    font(kSans, size, true);
    double x = kMarginX;
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      text_at(x + 3.0, y_ + size * 1.1, t.header[i]);
      x += widths[i];
    }
    y_ += row;
  }

  void table(const TableBlock& t) {
    if (t.header.empty()) return;
    double size = 8.0;
    font(kSans, size, true);
    std::vector<double> widths(t.header.size(), 0.0);
    for (std::size_t i = 0; i < t.header.size(); ++i)
      widths[i] = width_of(t.header[i]) + 6.0;
    font(kSans, size);
    for (const auto& r : t.rows)
      for (std::size_t i = 0; i < r.size() && i < widths.size(); ++i)
        widths[i] = std::max(widths[i], width_of(r[i]) + 6.0);
    double total = 0.0;
    for (double w : widths)
      total += w;
    if (total > kContentWidth) {
      const double scale = kContentWidth / total;
      size = std::max(4.0, size * scale);
      for (double& w : widths)
        w *= scale;
    } else {
      // Spread the spare width over the columns.
      for (double& w : widths)
        w += (kContentWidth - total) / static_cast<double>(widths.size());
    }
    const double row = size * 1.55;
    if (!t.title.empty()) {
      need(14.0 + 3.0 * row);
      colour(0.1, 0.1, 0.1);
      paragraph(t.title, 10.5, true);  // wrapped: some titles are a sentence
      y_ -= 2.0;
    } else {
      need(3.0 * row);
    }
    table_header(t, widths, size, row);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (y_ + row > bottom()) {
        finish_page();
        font(kSans, 8.0);
        colour(0.4, 0.4, 0.4);
        text_at(kMarginX, y_ + 8.0, t.title + " (continued)");
        y_ += 13.0;
        table_header(t, widths, size, row);
      }
      if (r % 2 == 1) {
        colour(0.97, 0.97, 0.97);
        cairo_rectangle(cr_, kMarginX, y_, kContentWidth, row);
        cairo_fill(cr_);
      }
      colour(0.1, 0.1, 0.1);
      font(kSans, size);
      double x = kMarginX;
      for (std::size_t i = 0; i < t.rows[r].size() && i < widths.size(); ++i) {
        const std::string& cell = t.rows[r][i];
        const bool right = i < t.numeric.size() && t.numeric[i];
        const double tx = right ? x + widths[i] - 3.0 - width_of(cell) : x + 3.0;
        text_at(tx, y_ + size * 1.1, cell);
        x += widths[i];
      }
      y_ += row;
    }
    colour(0.6, 0.6, 0.6);
    cairo_set_line_width(cr_, 0.5);
    cairo_move_to(cr_, kMarginX, y_);
    cairo_line_to(cr_, kMarginX + kContentWidth, y_);
    cairo_stroke(cr_);
    y_ += 10.0;
  }

  void image(const ImageBlock& img) {
    PngReader reader{&img.png};
    cairo_surface_t* png = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
    const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> guard(
        png, cairo_surface_destroy);
    check(cairo_surface_status(png), "cannot read a plot PNG");
    const double w = cairo_image_surface_get_width(png);
    const double h = cairo_image_surface_get_height(png);
    double scale = kContentWidth / w;
    const double room = bottom() - kMarginTop - 20.0;
    if (h * scale > room) scale = room / h;
    need(h * scale + 16.0);
    cairo_save(cr_);
    cairo_translate(cr_, kMarginX, y_);
    cairo_scale(cr_, scale, scale);
    cairo_set_source_surface(cr_, png, 0.0, 0.0);
    cairo_paint(cr_);
    cairo_restore(cr_);
    y_ += h * scale + 3.0;
    colour(0.33, 0.33, 0.33);
    paragraph(img.caption, 8.0);
    colour(0.1, 0.1, 0.1);
    y_ += 4.0;
  }

  void block(const Block& b) {
    if (const auto* p = std::get_if<Paragraph>(&b)) styled_paragraph(*p);
    if (const auto* pre = std::get_if<Preformatted>(&b)) preformatted(*pre);
    if (const auto* t = std::get_if<TableBlock>(&b)) table(*t);
    if (const auto* img = std::get_if<ImageBlock>(&b)) image(*img);
  }

  void cover() {
    colour(0.16, 0.36, 0.56);
    font(kSans, 24.0, true);
    text_at(kMarginX, y_ + 24.0, doc_.title);
    y_ += 38.0;
    colour(0.1, 0.1, 0.1);
    paragraph(doc_.subtitle, 14.0, true);
    y_ += 6.0;
    // The facts: the name in bold, the value wrapped beside it.
    for (const auto& [key, value] : doc_.cover) {
      need(14.0);
      font(kSans, 9.5, true);
      colour(0.1, 0.1, 0.1);
      text_at(kMarginX, y_ + 9.5, key);
      paragraph(value.empty() ? std::string("-") : value, 9.5, false, 125.0);
    }
    y_ += 10.0;
    for (const Block& b : doc_.cover_blocks)
      block(b);
    finish_page();
  }

  void contents() {
    font(kSans, 18.0, true);
    colour(0.16, 0.36, 0.56);
    text_at(kMarginX, y_ + 18.0, "Contents");
    y_ += 32.0;
    int on_page = 0;
    for (std::size_t i = 0; i < doc_.sections.size(); ++i) {
      if (on_page == kTocEntriesPerPage) {
        finish_page();
        on_page = 0;
      }
      font(kSans, 11.0);
      colour(0.1, 0.1, 0.1);
      const std::string entry = std::to_string(i + 1) + ". " + doc_.sections[i].title;
      const std::string page =
          i < known_pages_.size() ? std::to_string(known_pages_[i]) : std::string("?");
      text_at(kMarginX, y_ + 11.0, entry);
      const double page_x = kMarginX + kContentWidth - width_of(page);
      // Dot leaders between the title and its page.
      double x = kMarginX + width_of(entry) + 6.0;
      const double dot = width_of(". ");
      colour(0.6, 0.6, 0.6);
      for (; x + dot < page_x - 4.0; x += dot)
        text_at(x, y_ + 11.0, ".");
      colour(0.1, 0.1, 0.1);
      text_at(page_x, y_ + 11.0, page);
      y_ += 17.0;
      ++on_page;
    }
    finish_page();
  }

  void section(std::size_t i) {
    const Section& s = doc_.sections[i];
    if (s.new_page) {
      if (y_ > kMarginTop + 1.0) finish_page();
    } else {
      need(80.0);
    }
    section_pages_.push_back(page_);
    if (i < known_pages_.size()) {
      const std::string link = "page=" + std::to_string(known_pages_[i]);
      cairo_pdf_surface_add_outline(surface_, CAIRO_PDF_OUTLINE_ROOT, s.title.c_str(), link.c_str(),
                                    CAIRO_PDF_OUTLINE_FLAG_OPEN);
    }
    font(kSans, 16.0, true);
    colour(0.16, 0.36, 0.56);
    text_at(kMarginX, y_ + 16.0, std::to_string(i + 1) + ". " + s.title);
    y_ += 22.0;
    cairo_set_line_width(cr_, 1.2);
    cairo_move_to(cr_, kMarginX, y_);
    cairo_line_to(cr_, kMarginX + kContentWidth, y_);
    cairo_stroke(cr_);
    y_ += 10.0;
    colour(0.1, 0.1, 0.1);
    for (const Block& b : s.blocks)
      block(b);
  }

  const Document& doc_;
  std::vector<int> known_pages_;
  int page_count_ = 0;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  double y_ = 0.0;  // [pt] from the top of the page
  int page_ = 1;
  std::vector<int> section_pages_;
};

}  // namespace

std::string pdf_bytes(const Document& doc) {
  // Pass 1: where each section starts and how many pages there are.
  std::string draft;
  std::vector<int> pages;
  int page_count = 0;
  {
    Layout first(doc, draft, {}, 0);
    first.run();
    pages = first.section_pages();
    page_count = first.pages() - 1;
  }
  std::string out;
  Layout second(doc, out, pages, page_count);
  second.run();
  return out;
}

}  // namespace bhadyn::report
