#include <charconv>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "photic/core/atomic_file.h"
#include "photic/output/writers.h"
#include "shape_path.h"

namespace photic {

namespace {
// Fixed three decimals through std::to_chars: independent of the C/C++
// locale (no decimal comma) and of stream state, so the bytes are stable.
void appendNumber(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
  std::string_view s(buf, static_cast<std::size_t>(res.ptr - buf));
  // Tiny negative values round to "-0.000"; print them as the zero they are.
  if (s == "-0.000") s = "0.000";
  out.append(s);
}

std::string number(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

// Text for an attribute value. Control characters other than tab/newline are
// not allowed in XML 1.0 at all, so they are dropped.
std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
  }
  return out;
}

// id="layer-<name>" with everything outside [A-Za-z0-9_-] replaced by '-';
// repeated names get a numeric suffix because ids must be unique.
std::string layerId(const std::string& name, std::set<std::string>& used) {
  std::string id = "layer-";
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    id += keep ? c : '-';
  }
  std::string unique = id;
  for (int k = 2; used.count(unique) != 0; ++k) unique = id + "-" + std::to_string(k);
  used.insert(unique);
  return unique;
}

std::string hexColor(const std::string& color) {
  // Normalised through parseColor so "#ABC" and "#aabbcc" give the same bytes.
  const Rgb c = parseColor(color);
  static const char* digits = "0123456789abcdef";
  std::string out = "#";
  for (const double v : {c.r, c.g, c.b}) {
    const int byte = static_cast<int>(std::lround(v * 255));
    out += digits[byte / 16];
    out += digits[byte % 16];
  }
  return out;
}

// RFC 4648 base64 with padding and no line breaks (a data URI allows none).
void appendBase64(std::string& out, const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + (bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += alphabet[(v >> (6 * k)) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 0) return;
  std::uint32_t v = std::uint32_t{bytes[i]} << 16;
  if (rest == 2) v |= std::uint32_t{bytes[i + 1]} << 8;
  out += alphabet[(v >> 18) & 63];
  out += alphabet[(v >> 12) & 63];
  out += rest == 2 ? alphabet[(v >> 6) & 63] : '=';
  out += '=';
}

// An image as a layer of its own, stretched over the viewBox like the PNG
// writer stretches it. It is locked (sodipodi:insensitive) so that selecting
// lines in Inkscape does not grab the picture below them.
void appendImageLayer(std::string& out, const std::string& indent, const std::string& label,
                      const RasterImage& image, double opacity, const std::string& w, const std::string& h,
                      std::set<std::string>& usedIds) {
  out += indent + "<g inkscape:groupmode=\"layer\" inkscape:label=\"" + escapeXml(label) + "\" id=\"" +
         layerId(label, usedIds) + "\" sodipodi:insensitive=\"true\">\n";
  out += indent + "  <image x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" ";
  if (opacity != 1.0) out += "opacity=\"" + number(opacity) + "\" ";
  out += "preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,";
  appendBase64(out, encodePng(image));
  out += "\"/>\n" + indent + "</g>\n";
}

// traceContours' sink: path data "M x,y C x,y x,y x,y … Z", subpaths
// separated by a space.
struct SvgPathSink {
  std::string& out;
  bool first = true;
  void point(Vec2 p) const {
    appendNumber(out, p.x);
    out += ',';
    appendNumber(out, p.y);
  }
  void moveTo(Vec2 p) {
    out += first ? "M " : " M ";
    first = false;
    point(p);
  }
  void lineTo(Vec2, Vec2 to) const {
    out += " L ";
    point(to);
  }
  void curveTo(const CubicBezier& b) const {
    out += " C ";
    point(b.p1);
    out += ' ';
    point(b.p2);
    out += ' ';
    point(b.p3);
  }
  void close(Vec2, Vec2) const { out += " Z"; }
};

void appendShape(std::string& out, const FilledShape& shape, const LineStyle& style) {
  // A shape with nothing to draw gets no element, as single-point polylines.
  if (!detail::hasPath(shape)) return;
  out += "    <path fill=\"" + hexColor(shape.color.empty() ? style.color : shape.color) + "\" fill-opacity=\"" +
         number(style.opacity * shape.opacity) + "\" fill-rule=\"nonzero\" stroke=\"none\" d=\"";
  SvgPathSink sink{out};
  detail::traceContours(shape.contours, sink);
  out += "\"/>\n";
}

void appendLayer(std::string& out, const DrawingLayer& layer, const std::string& w, const std::string& h,
                 std::set<std::string>& usedIds) {
  const LineStyle& style = layer.style;
  out += "  <g inkscape:groupmode=\"layer\" inkscape:label=\"" + escapeXml(layer.name) + "\" id=\"" +
         layerId(layer.name, usedIds) + "\" fill=\"none\" stroke=\"" + hexColor(style.color) +
         "\" stroke-width=\"" + number(style.width) + "\" stroke-opacity=\"" + number(style.opacity) +
         "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  if (style.dashed) {
    const DashPattern dash = dashPattern(style);
    out += " stroke-dasharray=\"" + number(dash.on) + " " + number(dash.off) + "\"";
  }
  out += ">\n";
  for (const Polyline2D& line : layer.polylines) {
    // A single point has no direction to stroke; both writers leave it out.
    if (line.points.size() < 2) continue;
    out += line.closed ? "    <polygon " : "    <polyline ";
    // stroke-opacity on an element replaces the group's, so it carries the product.
    if (line.opacity != 1.0) out += "stroke-opacity=\"" + number(style.opacity * line.opacity) + "\" ";
    if (!line.color.empty()) out += "stroke=\"" + hexColor(line.color) + "\" ";
    out += "points=\"";
    bool first = true;
    for (const Vec2& p : line.points) {
      if (!first) out += ' ';
      first = false;
      appendNumber(out, p.x);
      out += ',';
      appendNumber(out, p.y);
    }
    out += "\"/>\n";
  }
  for (const FilledShape& shape : layer.shapes) appendShape(out, shape, style);
  if (layer.media && layer.mediaInSvg)
    appendImageLayer(out, "    ", layer.name + " media", *layer.media, style.opacity, w, h, usedIds);
  out += "  </g>\n";
}

bool hasImages(const Drawing& drawing) {
  if (drawing.underlay || drawing.paper) return true;
  for (const DrawingLayer& layer : drawing.layers)
    if (layer.media && layer.mediaInSvg) return true;
  return false;
}
}  // namespace

std::string svgDocument(const Drawing& drawing) {
  validateDrawing(drawing);
  const std::string w = std::to_string(drawing.width), h = std::to_string(drawing.height);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" ";
  // Declared only when used, so drawings without images keep their bytes.
  if (hasImages(drawing))
    out += "xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" "
           "xmlns:xlink=\"http://www.w3.org/1999/xlink\" ";
  out += "version=\"1.1\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  std::set<std::string> usedIds;
  if (drawing.paper) appendImageLayer(out, "  ", "paper", *drawing.paper, 1.0, w, h, usedIds);
  if (drawing.underlay) appendImageLayer(out, "  ", "shading", *drawing.underlay, 1.0, w, h, usedIds);
  for (const DrawingLayer& layer : drawing.layers) appendLayer(out, layer, w, h, usedIds);
  out += "</svg>\n";
  return out;
}

void writeSvg(const Drawing& drawing, const std::string& path) {
  // Built fully in memory first: a bad drawing throws before any file exists.
  writeFileAtomically(path, svgDocument(drawing));
}

}  // namespace photic
