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

void validateDrawing(const Drawing& drawing) {
  if (drawing.width < 1 || drawing.height < 1)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" +
                         std::to_string(drawing.height) + ": width and height must be at least 1");
  if (drawing.underlay) {
    const RasterImage& u = *drawing.underlay;
    if (u.width < 1 || u.height < 1)
      throw ParameterError("underlay size " + std::to_string(u.width) + "x" + std::to_string(u.height) +
                           ": width and height must be at least 1");
    if (u.rgba.size() != static_cast<std::size_t>(u.width) * u.height * 4)
      throw ParameterError("underlay of " + std::to_string(u.width) + "x" + std::to_string(u.height) +
                           " pixels holds " + std::to_string(u.rgba.size()) + " bytes instead of 4 per pixel");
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
      if (!(layer.polylines[i].opacity >= 0 && layer.polylines[i].opacity <= 1))
        throw ParameterError(where + "polyline " + std::to_string(i) + " opacity must be in [0, 1]");
      if (!layer.polylines[i].color.empty()) try {
          parseColor(layer.polylines[i].color);
        } catch (const ParameterError& e) {
          throw ParameterError(where + "polyline " + std::to_string(i) + ": " + e.what());
        }
      for (const Vec2& p : layer.polylines[i].points)
        if (!finite(p))
          throw ParameterError(where + "polyline " + std::to_string(i) + " has a non-finite point");
    }
  }
}

}  // namespace photic
