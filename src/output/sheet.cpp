#include "photic/output/sheet.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "photic/core/error.h"

namespace photic {

namespace {

// The raster writers' limit (output/raster.cpp); a larger sheet could not be
// written as PNG anyway, so it is refused before any memory is spent on it.
constexpr long long kMaxSheetSide = 16384;
// The label strip is twice the text size: half a text size of air on either
// side of the line, so a label is read as belonging to the panel next to it
// and not to the cell across the gutter.
constexpr double kStripPerFontSize = 2.0;
constexpr const char* kFontFamily = "DejaVu Sans";
constexpr const char* kEllipsis = "...";

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

std::string panelName(std::size_t k, const SheetPanel& p) {
  std::string name = "sheet panel " + std::to_string(k + 1);
  if (!p.label.empty()) name += " (\"" + p.label + "\")";
  return name;
}

void checkPanel(std::size_t k, const SheetPanel& p) {
  const RasterImage& img = p.image;
  if (img.width < 1 || img.height < 1)
    throw ParameterError(panelName(k, p) + ": image size " + std::to_string(img.width) + "x" +
                         std::to_string(img.height) + ", width and height must be >= 1");
  const std::size_t expected = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4;
  if (img.rgba.size() != expected)
    throw ParameterError(panelName(k, p) + ": image of " + std::to_string(img.width) + "x" +
                         std::to_string(img.height) + " pixels holds " + std::to_string(img.rgba.size()) +
                         " bytes instead of 4 per pixel (" + std::to_string(expected) + ")");
}

void checkStyle(const SheetStyle& s) {
  if (s.margin < 0) throw ParameterError("sheet margin must be >= 0 (got " + std::to_string(s.margin) + ")");
  if (s.gutter < 0) throw ParameterError("sheet gutter must be >= 0 (got " + std::to_string(s.gutter) + ")");
  if (!std::isfinite(s.labelScale) || s.labelScale < 0)
    throw ParameterError("sheet label scale must be a finite number >= 0");
  if (s.minLabelSize < 1)
    throw ParameterError("sheet minimum label size must be >= 1 (got " + std::to_string(s.minLabelSize) + ")");
  // parseColor names the colour and the expected form.
  parseColor(s.textColor);
  parseColor(s.background);
}

std::uint8_t toByte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

struct Bytes {
  std::uint32_t r, g, b;
};

Bytes bytesOf(const Rgb& c) { return {toByte(c.r), toByte(c.g), toByte(c.b)}; }

std::uint32_t over(std::uint32_t value, std::uint32_t alpha, std::uint32_t background) {
  return (value * alpha + background * (255 - alpha) + 127) / 255;
}

// Copies the panel into the surface, composited over the background, so the
// surface stays opaque and its premultiplied words equal straight colours.
void blitPanel(unsigned char* data, int stride, const RasterImage& img, int x0, int y0, Bytes bg) {
  const std::uint8_t* in = img.rgba.data();
  for (int y = 0; y < img.height; ++y) {
    unsigned char* row = data + static_cast<std::ptrdiff_t>(y0 + y) * stride;
    for (int x = 0; x < img.width; ++x, in += 4) {
      const std::uint32_t a = in[3];
      const std::uint32_t px = (0xffu << 24) | (over(in[0], a, bg.r) << 16) | (over(in[1], a, bg.g) << 8) |
                               over(in[2], a, bg.b);
      std::memcpy(row + 4 * static_cast<std::ptrdiff_t>(x0 + x), &px, 4);
    }
  }
}

double textWidth(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Drops whole UTF-8 characters from the end until text + "..." fits.
std::string ellipsize(cairo_t* cr, std::string text, double width) {
  while (!text.empty() && textWidth(cr, text + kEllipsis) > width) {
    // A character's continuation bytes (top bits 10), then its lead or ASCII byte.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty()) text.pop_back();
  }
  return text + kEllipsis;
}

// One line centred on (centreX, centreY). Vertical centring uses the font's
// ascent and descent, not this string's ink, so every label of a row sits on
// one baseline whatever its letters.
void drawLine(cairo_t* cr, const std::string& s, double centreX, double centreY) {
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  cairo_move_to(cr, centreX - textWidth(cr, s) / 2, centreY + (f.ascent - f.descent) / 2);
  cairo_show_text(cr, s.c_str());
}

void drawLabel(cairo_t* cr, const std::string& label, const SheetLayout::Rect& strip, int fontSize, int minSize) {
  // Half a text size of padding on each side keeps neighbouring labels apart.
  const double available = std::max(1.0, strip.width - fontSize / 2.0);
  double size = fontSize;
  cairo_set_font_size(cr, size);
  const double w = textWidth(cr, label);
  std::string text = label;
  if (w > available) {
    size = std::max<double>(std::min(minSize, fontSize), std::floor(size * available / w));
    cairo_set_font_size(cr, size);
    if (textWidth(cr, text) > available) text = ellipsize(cr, text, available);
  }
  drawLine(cr, text, strip.x + strip.width / 2.0, strip.y + strip.height / 2.0);
}

// Greedy word wrap; a word wider than the width gets a line of its own (the
// clip to the panel cuts it).
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, double width) {
  std::vector<std::string> lines;
  std::string current, word;
  const auto flushWord = [&] {
    if (word.empty()) return;
    const std::string candidate = current.empty() ? word : current + " " + word;
    if (!current.empty() && textWidth(cr, candidate) > width) {
      lines.push_back(current);
      current = word;
    } else {
      current = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n') {
      flushWord();
      if (c == '\n' && !current.empty()) {
        lines.push_back(current);
        current.clear();
      }
    } else {
      word += c;
    }
  }
  flushWord();
  if (!current.empty()) lines.push_back(current);
  return lines;
}

void drawNote(cairo_t* cr, const std::string& note, const SheetLayout::Rect& panel, int fontSize) {
  cairo_save(cr);
  cairo_rectangle(cr, panel.x, panel.y, panel.width, panel.height);
  cairo_clip(cr);
  cairo_set_font_size(cr, fontSize);
  const std::vector<std::string> lines = wrap(cr, note, std::max(1.0, panel.width - 2.0 * fontSize));
  const double lineHeight = 1.4 * fontSize;
  const double top = panel.y + panel.height / 2.0 - lineHeight * (static_cast<double>(lines.size()) - 1) / 2;
  for (std::size_t i = 0; i < lines.size(); ++i)
    drawLine(cr, lines[i], panel.x + panel.width / 2.0, top + lineHeight * static_cast<double>(i));
  cairo_restore(cr);
}

}  // namespace

SheetLayout::Rect SheetLayout::cell(int k) const {
  const int col = k % columns, row = k / columns;
  Rect r;
  r.x = margin + col * (cellWidth + gutter);
  r.y = margin + row * (cellHeight + labelHeight + gutter) + (placement == LabelPlacement::Above ? labelHeight : 0);
  r.width = cellWidth;
  r.height = cellHeight;
  return r;
}

SheetLayout::Rect SheetLayout::label(int k) const {
  const Rect c = cell(k);
  Rect r;
  r.x = c.x;
  r.y = placement == LabelPlacement::Above ? c.y - labelHeight : c.y + cellHeight;
  r.width = cellWidth;
  r.height = labelHeight;
  return r;
}

SheetLayout sheetLayout(const std::vector<SheetPanel>& panels, int columns, const SheetStyle& style) {
  if (panels.empty()) throw ParameterError("comparison sheet: no panels to compose");
  if (columns < 0)
    throw ParameterError("sheet columns must be >= 0 (0 = automatic; got " + std::to_string(columns) + ")");
  checkStyle(style);
  for (std::size_t k = 0; k < panels.size(); ++k) checkPanel(k, panels[k]);

  SheetLayout l;
  const int n = static_cast<int>(panels.size());
  l.columns = columns == 0 ? static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)) - 1e-9)) : columns;
  l.columns = std::clamp(l.columns, 1, n);
  l.rows = (n + l.columns - 1) / l.columns;
  for (const SheetPanel& p : panels) {
    l.cellWidth = std::max(l.cellWidth, p.image.width);
    l.cellHeight = std::max(l.cellHeight, p.image.height);
  }
  l.fontSize = std::max(style.minLabelSize, static_cast<int>(std::lround(l.cellHeight * style.labelScale)));
  const bool anyLabel = std::any_of(panels.begin(), panels.end(), [](const SheetPanel& p) { return !p.label.empty(); });
  l.labelHeight = anyLabel ? static_cast<int>(std::ceil(kStripPerFontSize * l.fontSize)) : 0;
  l.margin = style.margin;
  l.gutter = style.gutter;
  l.placement = style.placement;

  const long long w = 2LL * l.margin + static_cast<long long>(l.columns) * l.cellWidth + (l.columns - 1LL) * l.gutter;
  const long long h = 2LL * l.margin + static_cast<long long>(l.rows) * (l.cellHeight + l.labelHeight) +
                      (l.rows - 1LL) * l.gutter;
  if (w > kMaxSheetSide || h > kMaxSheetSide)
    throw ParameterError("comparison sheet of " + std::to_string(w) + "x" + std::to_string(h) +
                         " pixels: width and height must be <= " + std::to_string(kMaxSheetSide) +
                         " (use smaller panels or another column count)");
  l.width = static_cast<int>(w);
  l.height = static_cast<int>(h);
  return l;
}

RasterImage composeSheet(const std::vector<SheetPanel>& panels, int columns, const SheetStyle& style) {
  const SheetLayout layout = sheetLayout(panels, columns, style);
  const Bytes bg = bytesOf(parseColor(style.background));
  const Rgb ink = parseColor(style.textColor);

  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout.width, layout.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError("comparison sheet of " + std::to_string(layout.width) + "x" +
                         std::to_string(layout.height) + " pixels: cannot create the image (" +
                         cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::uint32_t bgWord = (0xffu << 24) | (bg.r << 16) | (bg.g << 8) | bg.b;
  for (int y = 0; y < layout.height; ++y) {
    unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < layout.width; ++x) std::memcpy(row + 4 * x, &bgWord, 4);
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const RasterImage& img = panels[k].image;
    const SheetLayout::Rect c = layout.cell(static_cast<int>(k));
    blitPanel(data, stride, img, c.x + (c.width - img.width) / 2, c.y + (c.height - img.height) / 2, bg);
  }
  cairo_surface_mark_dirty(surface.get());

  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  // Unhinted metrics: a label measures the same at every size, so shrinking
  // to fit is predictable, and the layout does not depend on the hinting
  // settings of the machine.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
  cairo_set_source_rgb(cr, ink.r, ink.g, ink.b);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int i = static_cast<int>(k);
    if (!panels[k].label.empty())
      drawLabel(cr, panels[k].label, layout.label(i), layout.fontSize, style.minLabelSize);
    if (!panels[k].note.empty()) {
      // The note covers the panel image, not the whole (possibly larger) cell.
      const SheetLayout::Rect c = layout.cell(i);
      const RasterImage& img = panels[k].image;
      const SheetLayout::Rect area{c.x + (c.width - img.width) / 2, c.y + (c.height - img.height) / 2, img.width,
                                   img.height};
      drawNote(cr, panels[k].note, area, layout.fontSize);
    }
  }
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("comparison sheet could not be drawn: ") + cairo_status_to_string(cairo_status(cr)));
  cairo_surface_flush(surface.get());

  // Opaque throughout, so the premultiplied words are the straight colours.
  RasterImage out;
  out.width = layout.width;
  out.height = layout.height;
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  std::uint8_t* dst = out.rgba.data();
  for (int y = 0; y < out.height; ++y) {
    const unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < out.width; ++x, dst += 4) {
      std::uint32_t px;
      std::memcpy(&px, row + 4 * x, 4);
      dst[0] = static_cast<std::uint8_t>((px >> 16) & 0xff);
      dst[1] = static_cast<std::uint8_t>((px >> 8) & 0xff);
      dst[2] = static_cast<std::uint8_t>(px & 0xff);
      dst[3] = 255;
    }
  }
  return out;
}

}  // namespace photic
