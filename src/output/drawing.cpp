#include <algorithm>
#include <cmath>
#include <string>

#include "photic/core/error.h"
#include "photic/output/Drawing.h"

namespace photic {

namespace {
int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

Rgb parseColor(const std::string& hex) {
  const auto bad = [&] {
    return ParameterError("colour '" + hex + "': expected #rrggbb or #rgb (hexadecimal digits)");
  };
  if (hex.empty() || hex[0] != '#' || (hex.size() != 7 && hex.size() != 4)) throw bad();
  int digits[6];
  const std::size_t n = hex.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    digits[i] = hexDigit(hex[i + 1]);
    if (digits[i] < 0) throw bad();
  }
  // "#rgb" is shorthand for "#rrggbb" (CSS/SVG rule), so each digit is doubled.
  const auto component = [&](int k) {
    const int v = n == 6 ? digits[2 * k] * 16 + digits[2 * k + 1] : digits[k] * 17;
    return v / 255.0;
  };
  return {component(0), component(1), component(2)};
}

DashPattern dashPattern(const LineStyle& style) {
  // Round caps grow every dash by one width, so the drawn dash is 5 widths and
  // the visible gap 3 widths. Hairlines still get dashes a few pixels long.
  const double base = std::max(style.width, 1.0);
  return {4 * base, 4 * base};
}

namespace {
// `what` names the image in the message ("underlay", "paper", "layer 'x': media").
void validateImage(const RasterImage& image, const std::string& what) {
  if (image.width < 1 || image.height < 1)
    throw ParameterError(what + " size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         ": width and height must be at least 1");
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw ParameterError(what + " of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " pixels holds " + std::to_string(image.rgba.size()) + " bytes instead of 4 per pixel");
}

// A colour field that may be empty (the layer's); the message names `what`.
void validateOwnColor(const std::string& color, const std::string& what) {
  if (color.empty()) return;
  try {
    parseColor(color);
  } catch (const ParameterError& e) {
    throw ParameterError(what + ": " + e.what());
  }
}

void validateShape(const FilledShape& shape, const std::string& what) {
  if (!(shape.opacity >= 0 && shape.opacity <= 1)) throw ParameterError(what + " opacity must be in [0, 1]");
  validateOwnColor(shape.color, what);
  for (std::size_t j = 0; j < shape.contours.size(); ++j)
    for (const CubicBezier& b : shape.contours[j])
      if (!finite(b.p0) || !finite(b.p1) || !finite(b.p2) || !finite(b.p3))
        throw ParameterError(what + " contour " + std::to_string(j) + " has a non-finite control point");
}
}  // namespace

void validateDrawing(const Drawing& drawing) {
  if (drawing.width < 1 || drawing.height < 1)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" +
                         std::to_string(drawing.height) + ": width and height must be at least 1");
  if (drawing.underlay) validateImage(*drawing.underlay, "underlay");
  if (drawing.paper) {
    const RasterImage& paper = *drawing.paper;
    validateImage(paper, "paper");
    // Drawn instead of the background, so nothing may show through it.
    for (std::size_t i = 3; i < paper.rgba.size(); i += 4)
      if (paper.rgba[i] != 255) {
        const std::size_t pixel = i / 4;
        throw ParameterError("paper pixel (" + std::to_string(pixel % paper.width) + ", " +
                             std::to_string(pixel / paper.width) + ") has alpha " + std::to_string(paper.rgba[i]) +
                             ": the paper must be opaque (alpha 255)");
      }
  }
  for (const DrawingLayer& layer : drawing.layers) {
    const std::string where = "layer '" + layer.name + "': ";
    try {
      parseColor(layer.style.color);
    } catch (const ParameterError& e) {
      throw ParameterError(where + e.what());
    }
    if (!std::isfinite(layer.style.width) || layer.style.width < 0)
      throw ParameterError(where + "stroke width must be a finite number >= 0");
    if (!(layer.style.opacity >= 0 && layer.style.opacity <= 1))
      throw ParameterError(where + "opacity must be in [0, 1]");
    for (std::size_t i = 0; i < layer.polylines.size(); ++i) {
      const std::string polyline = where + "polyline " + std::to_string(i);
      if (!(layer.polylines[i].opacity >= 0 && layer.polylines[i].opacity <= 1))
        throw ParameterError(polyline + " opacity must be in [0, 1]");
      validateOwnColor(layer.polylines[i].color, polyline);
      for (const Vec2& p : layer.polylines[i].points)
        if (!finite(p)) throw ParameterError(polyline + " has a non-finite point");
    }
    for (std::size_t i = 0; i < layer.shapes.size(); ++i)
      validateShape(layer.shapes[i], where + "shape " + std::to_string(i));
    if (layer.media) validateImage(*layer.media, where + "media");
  }
}

}  // namespace photic
