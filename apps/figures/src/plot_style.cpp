#include "plot_style.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace tactex::figures::detail {

namespace {

struct Rgb {
  PLINT r, g, b;
};

// Okabe-Ito colours, ordered so that the first few are the most distinct on white.
constexpr std::array<Rgb, kSeriesColourCount> kSeries = {{{0, 114, 178},
                                                          {230, 159, 0},
                                                          {0, 158, 115},
                                                          {213, 94, 0},
                                                          {204, 121, 167},
                                                          {86, 180, 233},
                                                          {80, 80, 80}}};

// Control points of a viridis-like ramp (position, red, green, blue in 0..255).
constexpr std::array<std::array<double, 4>, 9> kRamp = {{{0.000, 68, 1, 84},
                                                         {0.125, 72, 40, 120},
                                                         {0.250, 62, 74, 137},
                                                         {0.375, 49, 104, 142},
                                                         {0.500, 38, 130, 142},
                                                         {0.625, 31, 158, 137},
                                                         {0.750, 53, 183, 121},
                                                         {0.875, 109, 205, 89},
                                                         {1.000, 253, 231, 37}}};

struct PageMetrics {
  double width_mm = 0.0;
  double height_mm = 0.0;
  double char_mm = 0.0;
};

PageMetrics pageMetrics() {
  PLFLT x0 = 0.0;
  PLFLT x1 = 0.0;
  PLFLT y0 = 0.0;
  PLFLT y1 = 0.0;
  plgspa(&x0, &x1, &y0, &y1);
  PLFLT default_height = 0.0;
  PLFLT char_mm = 0.0;
  plgchr(&default_height, &char_mm);
  return {x1 - x0, y1 - y0, char_mm};
}

constexpr double kTitleLines = 3.2;

}  // namespace

PLINT seriesColour(int index) {
  return kFirstSeries + static_cast<PLINT>(((index % kSeriesColourCount) + kSeriesColourCount) %
                                           kSeriesColourCount);
}

void useFigurePalette() {
  // kBackground, kInk, kGrid, kSilhouette, kHole, kMarkerFill.
  std::vector<PLINT> r = {255, 0, 200, 150, 210, 255};
  std::vector<PLINT> g = {255, 0, 200, 160, 30, 255};
  std::vector<PLINT> b = {255, 0, 200, 185, 30, 255};
  for (const Rgb& colour : kSeries) {
    r.push_back(colour.r);
    g.push_back(colour.g);
    b.push_back(colour.b);
  }
  r.push_back(0);  // kScratchColour
  g.push_back(0);
  b.push_back(0);
  plscmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(r.size()));

  std::array<PLFLT, kRamp.size()> position{};
  std::array<PLFLT, kRamp.size()> red{};
  std::array<PLFLT, kRamp.size()> green{};
  std::array<PLFLT, kRamp.size()> blue{};
  for (std::size_t i = 0; i < kRamp.size(); ++i) {
    position[i] = kRamp[i][0];
    red[i] = kRamp[i][1] / 255.0;
    green[i] = kRamp[i][2] / 255.0;
    blue[i] = kRamp[i][3] / 255.0;
  }
  plscmap1n(256);
  plscmap1l(1, static_cast<PLINT>(kRamp.size()), position.data(), red.data(), green.data(),
            blue.data(), nullptr);
}

void useTranslucent(PLINT colour, double alpha) {
  PLINT r = 0;
  PLINT g = 0;
  PLINT b = 0;
  plgcol0(colour, &r, &g, &b);
  plscol0a(kScratchColour, r, g, b, std::clamp(alpha, 0.0, 1.0));
  plcol0(kScratchColour);
}

void useTextScale(int width_px, int height_px) {
  // The pngcairo page is laid out at 72 pixels per inch; PLplot's default character height
  // grows with the page area, which makes text on large figures needlessly big.
  constexpr double kMmPerPixel = 25.4 / 72.0;
  const double side_px = std::min(width_px, height_px);
  const double text_px = 7.0 + side_px / 110.0;
  plschr(text_px * kMmPerPixel, 1.0);
}

void drawPageTitle(const std::string& title) {
  PLFLT default_height = 0.0;
  PLFLT scaled_height = 0.0;
  plgchr(&default_height, &scaled_height);
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plschr(0.0, 1.25 * scaled_height / default_height);
  plcol0(kInk);
  plmtex("t", -1.6, 0.5, 0.5, title.c_str());
  plschr(0.0, scaled_height / default_height);
}

void drawFrame(const std::string& x_label, const std::string& y_label,
               const std::string& panel_title) {
  plcol0(kGrid);
  plwidth(1.0);
  plbox("g", 0.0, 0, "g", 0.0, 0);
  plcol0(kInk);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  plmtex("b", 3.0, 0.5, 0.5, x_label.c_str());
  plmtex("l", 4.2, 0.5, 0.5, y_label.c_str());
  if (!panel_title.empty()) plmtex("t", 1.0, 0.5, 0.5, panel_title.c_str());
}

void drawColourBar(double low, double high, const std::string& label) {
  PLFLT width = 0.0;
  PLFLT height = 0.0;
  const char* labels[] = {label.c_str()};
  const PLINT label_options[] = {PL_COLORBAR_LABEL_RIGHT};
  const char* axis_options[] = {"bcvtm"};
  const PLFLT ticks[] = {0.0};
  const PLINT sub_ticks[] = {0};
  const PLINT value_counts[] = {2};
  const PLFLT range[] = {low, high};
  const PLFLT* values[] = {range};
  plcol0(kInk);
  plcolorbar(&width, &height, PL_COLORBAR_GRADIENT | PL_COLORBAR_LABEL_RIGHT,
             PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.03, 0.0, 0.04, 1.0,
             kBackground, kInk, 1, 0.0, 1.0, 0, 0.0, 1, label_options, labels, 1, axis_options,
             ticks, sub_ticks, value_counts, values);
}

void drawLegend(const std::vector<LegendEntry>& entries, PLINT position, int columns) {
  const auto count = static_cast<PLINT>(entries.size());
  std::vector<PLINT> options;
  std::vector<PLINT> text_colours(entries.size(), kInk);
  std::vector<const char*> texts;
  std::vector<PLINT> colours;
  std::vector<PLINT> box_patterns(entries.size(), 0);
  std::vector<PLFLT> box_scales(entries.size(), 0.8);
  std::vector<PLFLT> box_line_widths(entries.size(), 1.0);
  std::vector<PLINT> line_styles(entries.size(), 1);
  std::vector<PLFLT> line_widths;
  std::vector<PLFLT> symbol_scales(entries.size(), 1.0);
  std::vector<PLINT> symbol_numbers(entries.size(), 1);
  std::vector<const char*> symbols;
  for (const LegendEntry& entry : entries) {
    switch (entry.kind) {
      case LegendEntry::Kind::kLine:
        options.push_back(PL_LEGEND_LINE);
        break;
      case LegendEntry::Kind::kBox:
        options.push_back(PL_LEGEND_COLOR_BOX);
        break;
      case LegendEntry::Kind::kSymbol:
        options.push_back(PL_LEGEND_SYMBOL);
        break;
      case LegendEntry::Kind::kLineAndSymbol:
        options.push_back(PL_LEGEND_LINE | PL_LEGEND_SYMBOL);
        break;
    }
    texts.push_back(entry.text.c_str());
    colours.push_back(entry.colour);
    line_widths.push_back(entry.line_width);
    symbols.push_back(entry.symbol.empty() ? kDotGlyph : entry.symbol.c_str());
  }
  PLFLT viewport_x0 = 0.0;
  PLFLT viewport_x1 = 0.0;
  PLFLT viewport_y0 = 0.0;
  PLFLT viewport_y1 = 0.0;
  plgvpd(&viewport_x0, &viewport_x1, &viewport_y0, &viewport_y1);
  const PageMetrics page = pageMetrics();
  const double symbol_width = 2.5 * page.char_mm / ((viewport_x1 - viewport_x0) * page.width_mm);
  PLFLT width = 0.0;
  PLFLT height = 0.0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR,
           position | PL_POSITION_VIEWPORT, 0.02, 0.02, symbol_width, kBackground, kInk, 1,
           (count + columns - 1) / columns, columns, count, options.data(), 1.0, 1.0, 2.0, 0.0,
           text_colours.data(), texts.data(), colours.data(), box_patterns.data(),
           box_scales.data(), box_line_widths.data(), colours.data(), line_styles.data(),
           line_widths.data(), colours.data(), symbol_scales.data(), symbol_numbers.data(),
           symbols.data());
}

void usePanelViewport(int index, const PanelGrid& grid, const PanelMargins& margins,
                      double aspect) {
  const PageMetrics page = pageMetrics();
  const double top = 1.0 - kTitleLines * page.char_mm / page.height_mm;
  const double bottom = grid.footer_lines * page.char_mm / page.height_mm;
  const double cell_w = (1.0 - grid.right_lines * page.char_mm / page.width_mm) / grid.columns;
  const double cell_h = (top - bottom) / grid.rows;
  const int row = index / grid.columns;
  const int column = index % grid.columns;
  const double x0 = column * cell_w + margins.left * page.char_mm / page.width_mm;
  const double x1 = (column + 1) * cell_w - margins.right * page.char_mm / page.width_mm;
  const double y1 = top - row * cell_h - margins.top * page.char_mm / page.height_mm;
  const double y0 = top - (row + 1) * cell_h + margins.bottom * page.char_mm / page.height_mm;
  if (aspect > 0.0) {
    plvpas(x0, x1, y0, y1, aspect);
  } else {
    plvpor(x0, x1, y0, y1);
  }
}

namespace {

// Characters of a UTF-8 string (continuation bytes do not count).
std::size_t glyphCount(const std::string& text) {
  std::size_t count = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0U) != 0x80U) ++count;
  }
  return count;
}

// Legend columns side by side that fit the page: each as wide as the longest entry (PLplot
// gives every column that width) plus its symbol, gap and spacing, with glyphs about 0.62
// character heights wide.
int footerColumns(const std::vector<LegendEntry>& entries) {
  std::size_t longest = 0;
  for (const LegendEntry& entry : entries)
    longest = std::max(longest, glyphCount(entry.text));
  const PageMetrics page = pageMetrics();
  const double column_mm = (0.62 * static_cast<double>(longest) + 6.0) * page.char_mm;
  const int fit = static_cast<int>(0.96 * page.width_mm / column_mm);
  return std::clamp(fit, 1, std::max(1, static_cast<int>(entries.size())));
}

}  // namespace

double footerLines(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return 0.0;
  const int columns = footerColumns(entries);
  const auto rows = static_cast<int>((entries.size() + columns - 1) / columns);
  return 1.6 + 2.0 * rows;
}

void drawFooterLegend(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const int columns = footerColumns(entries);
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  drawLegend(entries, PL_POSITION_BOTTOM | PL_POSITION_INSIDE, columns);
}

}  // namespace tactex::figures::detail
