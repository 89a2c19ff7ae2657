// photic-compare: compares two registered line drawings (PNG) pixel by pixel,
// SPEC 7 / docs/compare.md. Prints a table (or JSON) of the share of line
// pixels of each drawing that lie within 0..10 px of the other's lines, and
// optionally plots both distance histograms.
// Exit codes: 0 success, 1 bad input (files), 2 bad usage (flags).
// CLI11 lives only in this translation unit (its header is slow to compile).
#include <CLI/CLI.hpp>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include "photic/core/error.h"
#include "photic/evaluation/compare.h"
#include "photic/output/writers.h"
#include "../common/cli_text.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

constexpr const char* kProgram = "photic-compare";

using cli::UsageError;
using cli::oneLine;
using cli::lower;

double threshold(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw UsageError("--threshold: '" + text + "' is not a finite number");
  if (!(v > 0 && v <= 1)) throw UsageError("--threshold: the luminance threshold must be in (0, 1] (got " + text + ")");
  return v;
}

// ---- the histogram plot -----------------------------------------------------

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

// The smallest 1, 2 or 5 times a power of ten that is at least v.
double niceCeiling(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double alignX, double alignY) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.x_advance * alignX, y + e.height * alignY);
  cairo_show_text(cr, s.c_str());
}

// Both histograms as grouped bars, in percent of each direction's line pixels,
// so drawings with very different amounts of ink remain comparable.
RasterImage plotHistograms(const Comparison& c) {
  constexpr int W = 960, H = 560;
  constexpr double left = 80, right = 24, top = 56, bottom = 72;
  const double plotW = W - left - right, plotH = H - top - bottom;
  const int bins = c.maxBin + 1;
  const struct {
    const DirectedDistances* d;
    std::string label;
    double r, g, b;
  } series[] = {{&c.aToB, "A -> B (precision): " + fs::path(c.nameA).filename().string(), 0.13, 0.40, 0.75},
                {&c.bToA, "B -> A (recall): " + fs::path(c.nameB).filename().string(), 0.90, 0.45, 0.10}};

  auto share = [](const DirectedDistances& d, int bin) {
    return d.defined() ? 100.0 * static_cast<double>(d.histogram[bin]) / static_cast<double>(d.linePixels) : 0.0;
  };
  double peak = 0;
  for (const auto& s : series)
    for (int i = 0; i < bins; ++i) peak = std::max(peak, share(*s.d, i));
  const double yMax = peak > 0 ? niceCeiling(peak) : 100.0;

  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H));
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Horizontal grid and y ticks at tenths of the axis.
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1);
  for (int i = 0; i <= 10; ++i) {
    const double v = yMax * i / 10, y = top + plotH * (1 - v / yMax);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, std::round(y) + 0.5);
    cairo_line_to(cr, left + plotW, std::round(y) + 0.5);
    cairo_stroke(cr);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, left - 6, y, buf, 1, 0.5);
  }

  const double group = plotW / bins, bar = group * 0.4;
  for (int s = 0; s < 2; ++s) {
    cairo_set_source_rgb(cr, series[s].r, series[s].g, series[s].b);
    for (int i = 0; i < bins; ++i) {
      const double h = plotH * share(*series[s].d, i) / yMax;
      cairo_rectangle(cr, left + group * i + group * 0.1 + bar * s, top + plotH - h, bar, h);
    }
    cairo_fill(cr);
  }

  // Axes, x ticks (thinned so labels never overlap), the overflow bin as ">=N".
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, left + 0.5, top);
  cairo_line_to(cr, left + 0.5, top + plotH + 0.5);
  cairo_line_to(cr, left + plotW, top + plotH + 0.5);
  cairo_stroke(cr);
  const int step = std::max(1, static_cast<int>(std::ceil(bins * 34.0 / plotW)));
  for (int i = 0; i < bins; ++i) {
    if (i % step != 0 && i != c.maxBin) continue;
    if (i != c.maxBin && c.maxBin - i < step) continue;
    const double x = left + group * (i + 0.5);
    cairo_move_to(cr, std::round(x) + 0.5, top + plotH);
    cairo_line_to(cr, std::round(x) + 0.5, top + plotH + 5);
    cairo_stroke(cr);
    text(cr, x, top + plotH + 9, (i == c.maxBin ? ">=" : "") + std::to_string(i), 0.5, 1);
  }

  cairo_set_font_size(cr, 14);
  text(cr, left + plotW / 2, H - 22, "distance to the nearest line pixel of the other drawing (px, rounded)", 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, top + plotH / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  text(cr, 0, 0, "share of the direction's line pixels (%)", 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 16);
  text(cr, left + plotW / 2, 24, "Line-pixel distance histograms, " + std::to_string(c.width) + "x" +
                                     std::to_string(c.height), 0.5, 0.5);

  // Legend in the top-right corner of the plot area, where distances are
  // large and the bars of a reasonable match are low.
  cairo_set_font_size(cr, 13);
  double legendW = 0;
  for (const auto& s : series) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.label.c_str(), &e);
    legendW = std::max(legendW, e.x_advance);
  }
  legendW = std::min(legendW + 40, plotW - 20);
  const double lx = left + plotW - legendW - 10, ly = top + 10;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, lx, ly, legendW, 52);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_stroke(cr);
  for (int s = 0; s < 2; ++s) {
    const double y = ly + 10 + 22 * s;
    cairo_set_source_rgb(cr, series[s].r, series[s].g, series[s].b);
    cairo_rectangle(cr, lx + 10, y, 14, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, lx + 32, y + 6, series[s].label, 0, 0.5);
  }

  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("the plot could not be drawn: ") + cairo_status_to_string(cairo_status(cr)));
  cairo_surface_flush(surface.get());
  RasterImage image;
  image.width = W;
  image.height = H;
  image.rgba.resize(static_cast<std::size_t>(W) * H * 4);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  // ARGB32 is one native-endian word per pixel; the white paint keeps every
  // pixel opaque, so there is no premultiplication to undo.
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      std::uint32_t p;
      std::memcpy(&p, data + static_cast<std::size_t>(y) * stride + x * 4, 4);
      std::uint8_t* d = image.rgba.data() + (static_cast<std::size_t>(y) * W + x) * 4;
      d[0] = static_cast<std::uint8_t>(p >> 16);
      d[1] = static_cast<std::uint8_t>(p >> 8);
      d[2] = static_cast<std::uint8_t>(p);
      d[3] = 255;
    }
  return image;
}

// ---- the command line --------------------------------------------------------

const char* kFooter = R"(
A and B are PNG drawings of the same size (registered: same camera, same
framing). Line pixels are the dark pixels (luminance < --threshold) of an
opaque image, or the pixels with alpha > 0.5 of an image with transparency.
a_to_b measures A against B (precision, when A is the computer drawing and B
the hand drawing), b_to_a the reverse (recall). Within r px counts the exact
Euclidean distance <= r; the histogram bins distances rounded to whole pixels.
A drawing without line pixels is reported (n/a, JSON null) with exit code 0.

Exit codes: 0 success, 1 bad input file, 2 bad usage. See docs/compare.md.)";

void checkOutputFolder(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError(path + ": output folder '" + parent.string() + "' does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory");
}

int run(int argc, char** argv) {
  CLI::App app{"Compares two registered line drawings (PNG): distances between their line pixels."};
  app.footer(kFooter);
  std::string a, b, plot, thresholdText;
  bool json = false;
  CompareOptions options;
  app.add_option("A", a, "first drawing (PNG), e.g. the computer-generated one")->required();
  app.add_option("B", b, "second drawing (PNG) of the same size, e.g. the hand-drawn one")->required();
  app.add_flag("--json", json, "print the result as JSON instead of a table");
  app.add_option("--plot", plot, "also draw both distance histograms into OUT.png");
  app.add_option("--threshold", thresholdText, "luminance below which an opaque pixel is a line pixel (default 0.5)");
  app.add_option("--max-bin", options.maxBin, "last histogram bin, which also holds larger distances (default 20)")
      ->check(CLI::Range(1, 100000));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  if (app.count("--threshold")) options.rule.luminanceThreshold = threshold(thresholdText);
  if (app.count("--plot")) {
    if (lower(fs::path(plot).extension().string()) != ".png")
      throw UsageError("--plot " + plot + ": the plot is written as PNG; give a .png file name");
    checkOutputFolder(plot);
  }

  const Comparison c = compareFiles(a, b, options);
  // The plot is written before anything is printed, so a failed write leaves
  // neither a partial file nor a result that looks complete.
  if (!plot.empty()) {
    try {
      writePng(plotHistograms(c), plot);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(plot + ": " + e.what());
    }
  }
  for (const auto& w : comparisonWarnings(c)) std::cerr << kProgram << ": warning: " << oneLine(w) << "\n";
  std::cout << (json ? comparisonJson(c) : comparisonTable(c));
  // JSON mode keeps stdout a single document for the scripts that parse it.
  if (!plot.empty()) (json ? std::cerr : std::cout) << "wrote " << plot << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto error = [](const std::string& message, int code) {
    std::cerr << kProgram << ": error: " << oneLine(message) << "\n";
    return code;
  };
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    return error(e.what(), 2);
  } catch (const std::exception& e) {
    return error(e.what(), 1);
  } catch (...) {
    return error("unexpected internal error", 1);
  }
}
