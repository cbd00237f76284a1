// `bhadyn report` end to end on the main example (docs/validation.md, "Report"): the PDF's text
// (pdftotext -layout) holds the critical-speed table with the numbers of `critical-speeds --json`
// formatted as the report formats them; every page renders (pdftoppm), their count is the one
// the footers and the contents state, and each section starts on the page the contents give;
// the BHA page carries the schematic (ink in its upper half); the HTML renders in headless
// Chromium and every <img> is a data: URI that decodes to a valid PNG; bad input gives a clear
// error and the right exit code.

#include <cairo.h>
#include <gtest/gtest.h>
#include <nettle/base64.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bhadyn/model/format.hpp"
#include "support/run_bhadyn.hpp"

namespace bhadyn {
namespace {

namespace fs = std::filesystem;
constexpr auto run = test_support::run_bhadyn;
const std::string kCase = BHADYN_SOURCE_DIR "/examples/rotary-pendulum-12in.json";

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " > /dev/null 2>&1").c_str()) == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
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

// One folder per process: ctest runs each test in a process of its own, in parallel, and each
// makes the reports anew.
fs::path out_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("bhadyn_report_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// One PDF and one HTML of the example with critical speeds and statics, made once.
class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path d = out_dir();
    pdf_ = d / "report.pdf";
    html_ = d / "report.html";
    json_ = d / "critical_speeds.json";
    fs::remove(pdf_);
    fs::remove(html_);
    run("report " + kCase + " --analyses critical-speeds,statics -o " + pdf_.string(), pdf_rc_);
    run("report " + kCase + " --analyses critical-speeds,statics -o " + html_.string(), html_rc_);
    int rc = 0;
    run("critical-speeds " + kCase + " --json " + json_.string(), rc);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(out_dir(), ec);
  }
  static inline fs::path pdf_, html_, json_;
  static inline int pdf_rc_ = -1, html_rc_ = -1;
};

// The report's text of a column: format_column over the JSON values (what Table::column_text
// does with the SI values converted to rpm / Hz).
std::vector<std::string> column(const nlohmann::json& rows,
                                const std::function<double(const nlohmann::json&)>& get) {
  std::vector<double> v;
  for (const auto& r : rows)
    v.push_back(get(r));
  return units::format_column(v, 4);
}

TEST_F(ReportCli, PdfHoldsTheCriticalSpeedTableOfTheJson) {
  if (!have("pdftotext")) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  ASSERT_EQ(pdf_rc_, 0);
  const std::string text = shell("pdftotext -layout " + pdf_.string() + " -");
  ASSERT_NE(text.find("Critical rotary speeds"), std::string::npos);
  ASSERT_NE(text.find("Critical [rpm]"), std::string::npos) << "header with the units";
  const nlohmann::json j = nlohmann::json::parse(slurp(json_));
  const nlohmann::json& cs = j.at("critical_speeds");
  ASSERT_GE(cs.size(), 5u);
  const auto critical =
      column(cs, [](const nlohmann::json& r) { return r.at("rpm").get<double>(); });
  const auto low =
      column(cs, [](const nlohmann::json& r) { return r.at("band_rpm")[0].get<double>(); });
  const auto high =
      column(cs, [](const nlohmann::json& r) { return r.at("band_rpm")[1].get<double>(); });
  const auto hz =
      column(cs, [](const nlohmann::json& r) { return r.at("frequency_hz").get<double>(); });
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);)
    lines.push_back(l);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    // The row's cells in order: critical, band low, band high, mode, kind, frequency.
    const std::vector<std::string> cells = {critical[i],
                                            low[i],
                                            high[i],
                                            std::to_string(cs[i].at("mode").get<int>()),
                                            cs[i].at("kind").get<std::string>(),
                                            hz[i]};
    bool found = false;
    for (const std::string& l : lines) {
      std::size_t at = 0;
      bool all = true;
      for (const std::string& c : cells) {
        const std::size_t p = l.find(" " + c, at == 0 ? 0 : at);
        if (p == std::string::npos && !(at == 0 && l.rfind(c, 0) == 0)) {
          all = false;
          break;
        }
        at = (p == std::string::npos ? 0 : p + 1) + c.size();
      }
      if (all) {
        found = true;
        break;
      }
    }
    EXPECT_TRUE(found) << "row " << i << " (" << critical[i] << " rpm, " << hz[i]
                       << " Hz) is not in the PDF's text";
  }
  // The operating verdict and the coverage statement.
  const std::string verdict =
      "Operating speed " + units::format_number(j.at("operating_rpm").get<double>(), 4) +
      " rpm: " + (j.at("operating_in_band").get<bool>() ? "INSIDE an avoid band" : "outside");
  EXPECT_NE(text.find(verdict), std::string::npos) << verdict;
  EXPECT_NE(text.find("Coverage ("), std::string::npos);
}

// Pages of pdftotext's output (form feeds between pages).
std::vector<std::string> pages_of(const std::string& text) {
  std::vector<std::string> pages;
  std::size_t start = 0;
  for (std::size_t p = text.find('\f'); p != std::string::npos; p = text.find('\f', start)) {
    pages.push_back(text.substr(start, p - start));
    start = p + 1;
  }
  if (start < text.size() && text.find_first_not_of(" \n", start) != std::string::npos)
    pages.push_back(text.substr(start));
  return pages;
}

// A contents entry "N. Title ....... P" anywhere in a line of pdftotext's output. Parsed by hand:
// std::regex trips gcc 12's -Wmaybe-uninitialized in the sanitizer build (docs/reliability.md S6).
struct ContentsEntry {
  std::string number;
  std::string title;
  int page = 0;
};
std::optional<ContentsEntry> contents_entry(const std::string& line) {
  const auto digit = [&line](std::size_t i) {
    return i < line.size() && std::isdigit(static_cast<unsigned char>(line[i])) != 0;
  };
  for (std::size_t start = 0; start < line.size(); ++start) {
    if (!digit(start) || (start > 0 && digit(start - 1))) continue;
    std::size_t i = start;
    while (digit(i))
      ++i;
    const std::string number = line.substr(start, i - start);
    if (line.compare(i, 2, ". ") != 0) continue;
    i += 2;
    if (i >= line.size() || std::isalpha(static_cast<unsigned char>(line[i])) == 0) continue;
    const std::size_t dot = line.find('.', i);
    if (dot == std::string::npos) continue;
    std::string title = line.substr(i, dot - i);
    if (!title.empty() && title.back() == ' ') title.pop_back();
    std::size_t j = dot + 1;
    while (j < line.size() && (line[j] == ' ' || line[j] == '.'))
      ++j;
    std::size_t k = j;
    while (digit(k))
      ++k;
    if (k == j) continue;
    return ContentsEntry{number, title, std::stoi(line.substr(j, k - j))};
  }
  return std::nullopt;
}

TEST_F(ReportCli, PagesRenderAndTheContentsGiveTheirPages) {
  if (!have("pdftotext") || !have("pdftoppm"))
    GTEST_SKIP() << "pdftotext / pdftoppm (poppler-utils) are not installed";
  ASSERT_EQ(pdf_rc_, 0);
  const std::vector<std::string> pages =
      pages_of(shell("pdftotext -layout " + pdf_.string() + " -"));
  ASSERT_GE(pages.size(), 5u);
  // Every footer says "Page N of M" with its own N and the same M.
  for (std::size_t i = 0; i < pages.size(); ++i) {
    const std::string footer =
        "Page " + std::to_string(i + 1) + " of " + std::to_string(pages.size());
    EXPECT_NE(pages[i].find(footer), std::string::npos) << "page " << i + 1;
  }
  // The contents (page 2): "N. Title ....... P"; page P starts with the heading "N. Title".
  int entries = 0;
  std::stringstream ss(pages.at(1));
  for (std::string line; std::getline(ss, line);) {
    const std::optional<ContentsEntry> e = contents_entry(line);
    if (!e) continue;
    ++entries;
    const int page = e->page;
    ASSERT_GE(page, 3);
    ASSERT_LE(page, static_cast<int>(pages.size()));
    const std::string heading = e->number + ". " + e->title;
    EXPECT_NE(pages[page - 1].find(heading), std::string::npos)
        << "'" << heading << "' is not on page " << page;
  }
  EXPECT_EQ(entries, 5) << "case, BHA, survey, critical speeds, statics";
  // pdftoppm renders every page.
  const fs::path prefix = out_dir() / "page";
  for (const auto& e : fs::directory_iterator(out_dir()))
    if (e.path().filename().string().rfind("page-", 0) == 0) fs::remove(e.path());
  ASSERT_EQ(std::system(("pdftoppm -png -r 50 " + pdf_.string() + " " + prefix.string()).c_str()),
            0);
  int rendered = 0;
  for (const auto& e : fs::directory_iterator(out_dir()))
    if (e.path().filename().string().rfind("page-", 0) == 0) ++rendered;
  EXPECT_EQ(rendered, static_cast<int>(pages.size()));
}

// Pixels darker than light grey in [x0, x1) x [y0, y1) of a PNG (cairo reads it).
long ink(const std::string& png_path, double x0, double y0, double x1, double y1, int* width,
         int* height) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png_path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return -1;
  }
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s);
  const int h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  long n = 0;
  for (int y = static_cast<int>(y0 * h); y < static_cast<int>(y1 * h); ++y) {
    for (int x = static_cast<int>(x0 * w); x < static_cast<int>(x1 * w); ++x) {
      const auto* p = reinterpret_cast<const std::uint32_t*>(data + y * stride) + x;
      const int r = (*p >> 16) & 0xff, g = (*p >> 8) & 0xff, b = *p & 0xff;
      if (r + g + b < 3 * 200) ++n;
    }
  }
  if (width != nullptr) *width = w;
  if (height != nullptr) *height = h;
  cairo_surface_destroy(s);
  return n;
}

TEST_F(ReportCli, BhaPageHoldsTheSchematic) {
  if (!have("pdftoppm") || !have("pdftotext"))
    GTEST_SKIP() << "pdftoppm / pdftotext (poppler-utils) are not installed";
  ASSERT_EQ(pdf_rc_, 0);
  const std::vector<std::string> pages =
      pages_of(shell("pdftotext -layout " + pdf_.string() + " -"));
  int bha_page = 0;
  for (std::size_t i = 2; i < pages.size() && bha_page == 0; ++i)
    if (pages[i].find("2. BHA") != std::string::npos) bha_page = static_cast<int>(i) + 1;
  ASSERT_GT(bha_page, 0);
  const fs::path prefix = out_dir() / "bha";
  const std::string n = std::to_string(bha_page);
  ASSERT_EQ(std::system(("pdftoppm -png -r 50 -f " + n + " -l " + n + " -singlefile " +
                         pdf_.string() + " " + prefix.string())
                            .c_str()),
            0);
  int w = 0, h = 0;
  // The A4 page at 50 dpi is 414 x 585 px (595.3 x 841.9 pt, rounded up); the schematic PNG sits
  // below the BHA table: the lower three quarters of the page carry a plot's ink (axes, outline,
  // labels), far more than text.
  const long plot_ink = ink(prefix.string() + ".png", 0.08, 0.25, 0.92, 0.95, &w, &h);
  EXPECT_EQ(w, 414);
  EXPECT_EQ(h, 585);
  EXPECT_GT(plot_ink, 3000) << "the BHA page looks blank";
  // A margin stays white.
  EXPECT_EQ(ink(prefix.string() + ".png", 0.0, 0.0, 0.06, 0.9, nullptr, nullptr), 0);
}

// Every <img src="data:image/png;base64,..."> of the HTML, decoded.
std::vector<std::string> inline_images(const std::string& html, int& img_tags) {
  std::vector<std::string> out;
  img_tags = 0;
  const std::string key = "src=\"data:image/png;base64,";
  for (std::size_t p = html.find("<img"); p != std::string::npos; p = html.find("<img", p + 4)) {
    ++img_tags;
    const std::size_t end_tag = html.find('>', p);
    const std::size_t s = html.find(key, p);
    if (s == std::string::npos || s > end_tag) continue;
    const std::size_t b = s + key.size();
    const std::string data = html.substr(b, html.find('"', b) - b);
    base64_decode_ctx ctx;
    base64_decode_init(&ctx);
    std::string bytes(BASE64_DECODE_LENGTH(data.size()), '\0');
    std::size_t n = bytes.size();
    if (base64_decode_update(&ctx, &n, reinterpret_cast<std::uint8_t*>(bytes.data()), data.size(),
                             data.c_str()) == 1 &&
        base64_decode_final(&ctx) == 1) {
      bytes.resize(n);
      out.push_back(bytes);
    }
  }
  return out;
}

struct Reader {
  const std::string* bytes;
  std::size_t at = 0;
};
cairo_status_t read_png(void* c, unsigned char* data, unsigned int n) {
  auto* r = static_cast<Reader*>(c);
  if (r->at + n > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::copy_n(r->bytes->data() + r->at, n, data);
  r->at += n;
  return CAIRO_STATUS_SUCCESS;
}

TEST_F(ReportCli, HtmlImagesAreInlinePngs) {
  ASSERT_EQ(html_rc_, 0);
  const std::string html = slurp(html_);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "nothing loaded from outside";
  EXPECT_EQ(html.find("<link"), std::string::npos) << "CSS inline";
  int tags = 0;
  const std::vector<std::string> images = inline_images(html, tags);
  // bha, well, critical-speeds, mode-shapes, bending-moment.
  EXPECT_EQ(tags, 5);
  ASSERT_EQ(static_cast<int>(images.size()), tags) << "an <img> without a decodable data: URI";
  for (const std::string& png : images) {
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    Reader r{&png};
    cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_png, &r);
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(s), 1200);
    cairo_surface_destroy(s);
  }
}

TEST_F(ReportCli, HtmlRendersInHeadlessChromium) {
  const char* chromium =
      have("chromium") ? "chromium" : (have("chromium-browser") ? "chromium-browser" : nullptr);
  if (chromium == nullptr) GTEST_SKIP() << "chromium is not installed";
  ASSERT_EQ(html_rc_, 0);
  const fs::path shot = out_dir() / "html.png";
  fs::remove(shot);
  const std::string cmd = std::string(chromium) +
                          " --headless --no-sandbox --disable-gpu --hide-scrollbars "
                          "--user-data-dir=" +
                          (out_dir() / "chromium-profile").string() +
                          " --screenshot=" + shot.string() + " --window-size=1200,3000 file://" +
                          html_.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  int w = 0, h = 0;
  // Title, cover table, contents and the first sections: text and the BHA schematic.
  const long n = ink(shot.string(), 0.0, 0.0, 1.0, 1.0, &w, &h);
  EXPECT_EQ(w, 1200);
  EXPECT_EQ(h, 3000);
  EXPECT_GT(n, 20000) << "the HTML screenshot looks blank";
}

TEST(ReportCliErrors, UnknownAnalysis) {
  const std::string out =
      shell(std::string(BHADYN_BINARY) + " report " + kCase +
            " --analyses critical-speeds,no-such -o /tmp/x.pdf 2>&1; echo rc=$?");
  EXPECT_NE(out.find("--analyses: unknown analysis 'no-such': expected one of critical-speeds"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("rc=2"), std::string::npos) << out;
}

TEST(ReportCliErrors, UnknownExtension) {
  const std::string out = shell(std::string(BHADYN_BINARY) + " report " + kCase +
                                " -o /tmp/report.docx 2>&1; echo rc=$?");
  EXPECT_NE(out.find("expected a .html or .pdf file"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=2"), std::string::npos) << out;
}

TEST(ReportCliErrors, UnwritableOutput) {
  const std::string out = shell(std::string(BHADYN_BINARY) + " report " + kCase +
                                " -o /no-such-folder/report.pdf 2>&1; echo rc=$?");
  EXPECT_NE(out.find("/no-such-folder"), std::string::npos) << out;
  EXPECT_NE(out.find("rc=1"), std::string::npos) << out;
}

}  // namespace
}  // namespace bhadyn
