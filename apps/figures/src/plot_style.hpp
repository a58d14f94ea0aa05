// The look every figure shares: palette, text size, page title, framed axes, colour bar and
// legend. All calls act on the current PLplot stream (a PlotStream in scope).
#pragma once

#include <plplot.h>

#include <string>
#include <vector>

namespace tactex::figures::detail {

// Colour-map-0 indices set by useFigurePalette().
enum PaletteIndex : PLINT {
  kBackground = 0,  // white page
  kInk = 1,         // text, axes, frames
  kGrid = 2,        // light grey guide lines
  kSilhouette = 3,  // grey-blue fill of an object's shape
  kHole = 4,        // red outline of a hole
  kMarkerFill = 5,  // white body of a marker drawn over a colour map
  kFirstSeries = 6  // the first of kSeriesColourCount colours for series and groups
};
inline constexpr int kSeriesColourCount = 7;
// One more index after the series colours, rewritten by useTranslucent().
inline constexpr PLINT kScratchColour = kFirstSeries + kSeriesColourCount;

// Colour of series `index`, from a palette whose neighbours stay distinguishable for
// colour-blind readers; cycles after kSeriesColourCount.
[[nodiscard]] PLINT seriesColour(int index);

// Colour map 0 as in PaletteIndex, colour map 1 a perceptually uniform dark-blue -> green ->
// yellow ramp (low -> high). Call before plinit().
void useFigurePalette();

// Makes a translucent copy of palette colour `colour` (alpha in [0, 1]) the current colour.
void useTranslucent(PLINT colour, double alpha);

// Character height scaled with the page so that text stays readable at any figure size.
void useTextScale(int width_px, int height_px);

// A title centred over the whole page, larger than the other text.
void drawPageTitle(const std::string& title);

// Frames the current viewport and window with ticks, numbers, grid lines and the labels.
// `panel_title` goes over the frame (empty: none).
void drawFrame(const std::string& x_label, const std::string& y_label,
               const std::string& panel_title);

// A vertical colour bar right of the current viewport spanning [low, high] of colour map 1,
// with `label` (quantity and unit) beside it.
void drawColourBar(double low, double high, const std::string& label);

struct LegendEntry {
  enum class Kind { kLine, kBox, kSymbol, kLineAndSymbol };
  Kind kind = Kind::kLine;
  std::string text;
  PLINT colour = kInk;
  double line_width = 2.0;
  std::string symbol;  // for kSymbol and kLineAndSymbol: a UTF-8 glyph
};

// A framed legend at `position` (PL_POSITION_* flags, relative to the current viewport), its
// entries row by row in `columns` columns.
void drawLegend(const std::vector<LegendEntry>& entries, PLINT position, int columns = 1);

// Margins around a panel in character heights of the current text size.
struct PanelMargins {
  double left = 7.0;
  double right = 2.0;
  double bottom = 4.5;
  double top = 2.5;
};

// Where panels go on the page: a grid of `rows` x `columns` below the page title, above a
// band of `footer_lines` character heights kept free for a page legend and left of a band of
// `right_lines` kept free for a colour bar that serves every panel.
struct PanelGrid {
  int rows = 1;
  int columns = 1;
  double footer_lines = 0.0;
  double right_lines = 0.0;
};

// The room a colour bar with its numbers and label takes right of a panel (in character
// heights).
inline constexpr double kColourBarLines = 12.0;

// Sets the viewport of panel `index` (row-major in `grid`) inside `margins`, keeping `aspect`
// (viewport height / width on the page; <= 0 for any).
void usePanelViewport(int index, const PanelGrid& grid, const PanelMargins& margins, double aspect);

// The footer band (PanelGrid::footer_lines) a page legend of `entries` needs: as many entries
// side by side as fit the page width, in as many rows as that takes.
[[nodiscard]] double footerLines(const std::vector<LegendEntry>& entries);

// A framed legend centred at the bottom of the page, laid out as footerLines() assumes.
void drawFooterLegend(const std::vector<LegendEntry>& entries);

// The Unicode glyphs used for data points, chosen to render in the fonts PLplot's cairo
// driver finds through fontconfig.
inline constexpr const char* kDotGlyph = "•";
inline constexpr const char* kCircleGlyph = "○";

}  // namespace tactex::figures::detail
