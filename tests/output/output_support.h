// What the output tests (and the CLI's PDF tests) share: pixel access,
// counting in documents, the PNGs embedded in an SVG, a PDF's MediaBox, the
// missing-folder check every writer passes, closed Bézier contours with
// their exact areas, and a 2 × 2 box downsampling.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/output/Drawing.h"
#include "support/temp_dir.h"

namespace photic::testing {

struct Pixel {
  int r, g, b, a;
};
inline Pixel pixelAt(const RasterImage& img, int x, int y) {
  const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
  return {p[0], p[1], p[2], p[3]};
}

inline std::size_t countOf(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

inline std::vector<std::uint8_t> decodeBase64(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else break;  // '=' padding ends the data
    buffer = (buffer << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

// The decoded bytes of every base64 PNG data URI, in document order.
inline std::vector<std::vector<std::uint8_t>> embeddedPngs(const std::string& svg) {
  std::vector<std::vector<std::uint8_t>> pngs;
  const std::string prefix = "xlink:href=\"data:image/png;base64,";
  for (std::size_t pos = svg.find(prefix); pos != std::string::npos; pos = svg.find(prefix, pos)) {
    pos += prefix.size();
    const std::size_t end = svg.find('"', pos);
    pngs.push_back(decodeBase64(svg.substr(pos, end - pos)));
    pos = end;
  }
  return pngs;
}

// validateDrawing's message, empty when the drawing is valid.
inline std::string validationMessage(const Drawing& drawing) {
  try {
    validateDrawing(drawing);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return {};
}

// The numbers of a PDF's first /MediaBox [ x0 y0 x1 y1 ] (the page
// dictionary is not compressed); empty when absent.
inline std::vector<double> mediaBox(const std::string& pdf) {
  const std::size_t key = pdf.find("/MediaBox");
  if (key == std::string::npos) return {};
  const std::size_t open = pdf.find('[', key), close = pdf.find(']', key);
  std::istringstream in(pdf.substr(open + 1, close - open - 1));
  in.imbue(std::locale::classic());
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

// write(target) for a target in a folder of dir that does not exist throws
// InputError naming the target and leaves dir empty.
template <class Write>
void expectMissingFolderFails(const TempDir& dir, const std::string& fileName, Write write) {
  const std::string target = (dir.path / "missing" / fileName).string();
  try {
    write(target);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

// A circle of radius r round c as four quarter arcs (control distance
// 4/3 tan(π/8) r), counter-clockwise in (x, y) or clockwise.
inline std::vector<CubicBezier> circleContour(Vec2 c, double r, bool counterClockwise = true) {
  const double k = 4.0 / 3.0 * std::tan(M_PI / 8) * r;
  std::vector<CubicBezier> arcs;
  for (int q = 0; q < 4; ++q) {
    const double a0 = q * M_PI / 2, a1 = (q + 1) * M_PI / 2;
    const Vec2 u0{std::cos(a0), std::sin(a0)}, u1{std::cos(a1), std::sin(a1)};
    const Vec2 t0{-u0.y, u0.x}, t1{-u1.y, u1.x};
    arcs.push_back({c + u0 * r, c + u0 * r + t0 * k, c + u1 * r - t1 * k, c + u1 * r});
  }
  if (counterClockwise) return arcs;
  std::vector<CubicBezier> reversed;
  for (auto it = arcs.rbegin(); it != arcs.rend(); ++it) reversed.push_back({it->p3, it->p2, it->p1, it->p0});
  return reversed;
}

// Signed area ½ ∮ (x dy − y dx) of a closed contour, exactly: x y' − y x' of
// a cubic is a polynomial of degree 4 in t, which 3-point Gauss–Legendre
// integrates exactly.
inline double contourArea(const std::vector<CubicBezier>& contour) {
  const double nodes[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double weights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double area = 0;
  for (const CubicBezier& b : contour)
    for (int i = 0; i < 3; ++i) {
      const double t = nodes[i], s = 1 - t;
      const Vec2 p = b.p0 * (s * s * s) + b.p1 * (3 * s * s * t) + b.p2 * (3 * s * t * t) + b.p3 * (t * t * t);
      const Vec2 d = (b.p1 - b.p0) * (3 * s * s) + (b.p2 - b.p1) * (6 * s * t) + (b.p3 - b.p2) * (3 * t * t);
      area += weights[i] * 0.5 * (p.x * d.y - p.y * d.x);
    }
  return area;
}

// Sum over pixels of the ink coverage of a black-on-white image: 1 − red/255.
inline double inkCoverage(const RasterImage& img) {
  double sum = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) sum += 1 - img.rgba[i] / 255.0;
  return sum;
}

// Each channel of every 2 × 2 block averaged (straight values of opaque
// images), half the size.
inline RasterImage downsample2(const RasterImage& img) {
  RasterImage out;
  out.width = img.width / 2;
  out.height = img.height / 2;
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx)
            sum += img.rgba[(static_cast<std::size_t>(2 * y + dy) * img.width + 2 * x + dx) * 4 + c];
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
  return out;
}

}  // namespace photic::testing
