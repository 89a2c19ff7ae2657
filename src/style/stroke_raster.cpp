// A DBSC stroke's triangles with arc-length texture coordinates, and their
// 16-sample rasterisation (SPEC §5.3, §5.6).
#include "stroke_raster.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "photic/dbsc/outline.h"

namespace photic::style_detail {

namespace {

constexpr int kColumns = 5;  // triangulate()'s strip rows: u = -1, -0.5, 0, 0.5, 1
constexpr int kCentreColumn = 2;

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

Vec2 unitOr(Vec2 v, Vec2 fallback) {
  const double n = norm(v);
  return n > 0 && std::isfinite(n) ? v * (1 / n) : fallback;
}

// The cap coordinates of a vertex at p around the row centre c (radius r,
// unit tangent T), the row's arc length sRow.
TextureCoords capCoords(Vec2 p, Vec2 c, Vec2 tangent, double r, double sRow) {
  const Vec2 d = p - c, left{tangent.y, -tangent.x};  // envelope.h: left leans along (E, -D)
  const double along = dot(d, tangent);
  if (!(r > 0)) return {float(sRow + along), 0, 0};
  return {float(sRow + along), float(std::clamp(dot(d, left) / r, -1.0, 1.0)), float(std::abs(along) / r)};
}

// One edge of a triangle as the linear form a x + b y + c, >= 0 inside.
struct Edge {
  double a, b, c;
  double at(double x, double y) const { return a * x + b * y + c; }
};
Edge edgeThrough(Vec2 p, Vec2 q) { return {-(q.y - p.y), q.x - p.x, (q.y - p.y) * p.x - (q.x - p.x) * p.y}; }

// Bit k set where sample k of the pixel lies on the inner side of all three
// edges (corner: each edge's value at the pixel's corner; offset: its change
// to each sample). Small triangles leave most pixels partly covered, so this
// is the rasteriser's inner loop: two lanes at a time and no branches, with
// the same additions and comparisons as one sample at a time.
std::uint16_t sampleMask(const double corner[3], const double offset[3][16]) {
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d c0 = _mm_set1_pd(corner[0]), c1 = _mm_set1_pd(corner[1]), c2 = _mm_set1_pd(corner[2]);
  unsigned bits = 0;
  for (int k = 0; k < 16; k += 2) {
    const __m128d in0 = _mm_cmpge_pd(_mm_add_pd(c0, _mm_loadu_pd(&offset[0][k])), zero);
    const __m128d in1 = _mm_cmpge_pd(_mm_add_pd(c1, _mm_loadu_pd(&offset[1][k])), zero);
    const __m128d in2 = _mm_cmpge_pd(_mm_add_pd(c2, _mm_loadu_pd(&offset[2][k])), zero);
    bits |= unsigned(_mm_movemask_pd(_mm_and_pd(_mm_and_pd(in0, in1), in2))) << k;
  }
  return std::uint16_t(bits);
#else
  unsigned bits = 0;
  for (int k = 0; k < 16; ++k)
    bits |= unsigned((corner[0] + offset[0][k] >= 0) & (corner[1] + offset[1][k] >= 0) &
                     (corner[2] + offset[2][k] >= 0))
            << k;
  return std::uint16_t(bits);
#endif
}

}  // namespace

PreparedStroke prepareStroke(const DiskBSpline& curve, double tolerance) {
  StrokeMesh mesh = triangulate(curve, tolerance);
  PreparedStroke out;
  out.positions = std::move(mesh.positions);
  out.triangles = std::move(mesh.triangles);
  const std::size_t n = out.positions.size();
  out.coords.resize(n);
  const int rows = mesh.stripVertices / kColumns;
  if (rows > 0) {
    std::vector<double> s(std::size_t(rows), 0.0);
    double widthSum = 0;
    for (int i = 0; i < rows; ++i) {
      const std::size_t row = std::size_t(i) * kColumns;
      if (i > 0) s[std::size_t(i)] = s[std::size_t(i) - 1] + norm(out.positions[row + kCentreColumn] -
                                                                  out.positions[row - kColumns + kCentreColumn]);
      widthSum += norm(out.positions[row + kColumns - 1] - out.positions[row]);
      for (int j = 0; j < kColumns; ++j)
        out.coords[row + std::size_t(j)] = {float(s[std::size_t(i)]), float(mesh.tu[row + std::size_t(j)].y), 0};
    }
    out.length = s.back();
    out.radius = widthSum / (2 * rows);
    // Cap fans: the end cap's vertices carry the last row's t, the start
    // cap's the first row's (outline.h); with one row both caps share it.
    struct CapRow {
      Vec2 centre, tangent;
      double radius, s;
    };
    const auto capRow = [&](int i) {
      const std::size_t row = std::size_t(i) * kColumns;
      const DiskPoint d = evaluate(curve, mesh.tu[row].x);
      const Vec2 chord = rows > 1 ? out.positions[std::size_t(std::min(i + 1, rows - 1)) * kColumns + kCentreColumn] -
                                        out.positions[std::size_t(std::max(i - 1, 0)) * kColumns + kCentreColumn]
                                  : Vec2{1, 0};
      return CapRow{out.positions[row + kCentreColumn], unitOr(d.dcentre, unitOr(chord, {1, 0})), d.radius,
                    s[std::size_t(i)]};
    };
    const CapRow first = capRow(0), last = capRow(rows - 1);
    const double lastT = mesh.tu[std::size_t(rows - 1) * kColumns].x;
    for (std::size_t v = std::size_t(mesh.stripVertices); v < n; ++v) {
      const CapRow& r = mesh.tu[v].x == lastT ? last : first;
      out.coords[v] = capCoords(out.positions[v], r.centre, r.tangent, r.radius, r.s);
    }
  } else if (n > 0) {
    // No envelope point anywhere: a fan over the largest disk, centre first.
    const Vec2 c = out.positions[0];
    const double r = n > 1 ? norm(out.positions[1] - c) : 0;
    const Vec2 tangent = unitOr(evaluate(curve, mesh.tu[0].x).dcentre, {1, 0});
    for (std::size_t v = 0; v < n; ++v) out.coords[v] = capCoords(out.positions[v], c, tangent, r, 0);
    out.radius = r;
  }
  out.minX = out.minY = std::numeric_limits<double>::infinity();
  out.maxX = out.maxY = -std::numeric_limits<double>::infinity();
  for (const Vec2& p : out.positions) {
    out.minX = std::min(out.minX, p.x), out.maxX = std::max(out.maxX, p.x);
    out.minY = std::min(out.minY, p.y), out.maxY = std::max(out.maxY, p.y);
  }
  return out;
}

StrokeTile::StrokeTile(int x0, int y0, int width, int height)
    : x0_(x0), y0_(y0), width_(width), height_(height), mask_(std::size_t(width) * std::size_t(height), 0),
      coords_(mask_.size()), source_(mask_.size(), 0), touchedMinX_(width), touchedMinY_(height), touchedMaxX_(-1),
      touchedMaxY_(-1) {}

double StrokeTile::coverage(int x, int y) const { return std::popcount(mask(x, y)) / 16.0; }

void StrokeTile::clear() {
  for (int y = touchedMinY_; y <= touchedMaxY_; ++y) {
    const std::size_t row = std::size_t(y) * std::size_t(width_);
    std::fill(mask_.begin() + std::ptrdiff_t(row + std::size_t(touchedMinX_)),
              mask_.begin() + std::ptrdiff_t(row + std::size_t(touchedMaxX_) + 1), std::uint16_t(0));
    std::fill(source_.begin() + std::ptrdiff_t(row + std::size_t(touchedMinX_)),
              source_.begin() + std::ptrdiff_t(row + std::size_t(touchedMaxX_) + 1), std::uint8_t(0));
  }
  touchedMinX_ = width_, touchedMinY_ = height_, touchedMaxX_ = touchedMaxY_ = -1;
}

void StrokeTile::draw(const PreparedStroke& stroke, int triangle) {
  const int* t = &stroke.triangles[std::size_t(triangle) * 3];
  int ia = t[0], ib = t[1], ic = t[2];
  Vec2 a = stroke.positions[std::size_t(ia)], b = stroke.positions[std::size_t(ib)],
       c = stroke.positions[std::size_t(ic)];
  double area = cross(b - a, c - a);
  if (!(std::abs(area) > 0) || !std::isfinite(area)) return;
  if (area < 0) std::swap(b, c), std::swap(ib, ic), area = -area;
  // Weights: edge bc gives a's, ca gives b's, ab gives c's.
  const Edge ea = edgeThrough(b, c), eb = edgeThrough(c, a), ec = edgeThrough(a, b);
  const int px0 = std::max(x0_, int(std::floor(std::min({a.x, b.x, c.x}))));
  const int px1 = std::min(x0_ + width_ - 1, int(std::floor(std::max({a.x, b.x, c.x}))));
  const int py0 = std::max(y0_, int(std::floor(std::min({a.y, b.y, c.y}))));
  const int py1 = std::min(y0_ + height_ - 1, int(std::floor(std::max({a.y, b.y, c.y}))));
  const TextureCoords &ta = stroke.coords[std::size_t(ia)], &tb = stroke.coords[std::size_t(ib)],
                      &tc = stroke.coords[std::size_t(ic)];
  // Per edge: its value at each sample relative to the pixel's corner, and
  // its least and largest change over the pixel's square, so a pixel wholly
  // inside (every sample covered) or wholly outside one edge needs no
  // per-sample test.
  const Edge* edges[3] = {&ea, &eb, &ec};
  double offset[3][16], low[3], high[3];
  for (int e = 0; e < 3; ++e) {
    for (int k = 0; k < 16; ++k) offset[e][k] = edges[e]->a * (k + 0.5) / 16 + edges[e]->b * (kSampleRow[k] + 0.5) / 16;
    low[e] = std::min(0.0, edges[e]->a) + std::min(0.0, edges[e]->b);
    high[e] = std::max(0.0, edges[e]->a) + std::max(0.0, edges[e]->b);
  }
  for (int py = py0; py <= py1; ++py)
    for (int px = px0; px <= px1; ++px) {
      double corner[3];
      bool outside = false, full = true;
      for (int e = 0; e < 3; ++e) {
        corner[e] = edges[e]->at(px, py);
        outside = outside || corner[e] + high[e] < 0;
        full = full && corner[e] + low[e] >= 0;
      }
      if (outside) continue;
      const std::size_t i = index(px, py);
      std::uint16_t bits = 0xffff;
      // A pixel that earlier triangles cover wholly needs no sample test:
      // only its coordinates may still improve (below).
      if (!full && mask_[i] != 0xffff) {
        bits = sampleMask(corner, offset);
        if (bits == 0) continue;
      }
      mask_[i] |= bits;
      touchedMinX_ = std::min(touchedMinX_, px - x0_), touchedMaxX_ = std::max(touchedMaxX_, px - x0_);
      touchedMinY_ = std::min(touchedMinY_, py - y0_), touchedMaxY_ = std::max(touchedMaxY_, py - y0_);
      const double cx = px + 0.5, cy = py + 0.5;
      double wa = ea.at(cx, cy) / area, wb = eb.at(cx, cy) / area, wc = ec.at(cx, cy) / area;
      const std::uint8_t from = wa >= 0 && wb >= 0 && wc >= 0 ? 2 : 1;
      if (from <= source_[i]) continue;
      if (from == 1) {
        // Outside the triangle: the nearest barycentric point, roughly.
        wa = std::max(wa, 0.0), wb = std::max(wb, 0.0), wc = std::max(wc, 0.0);
        const double sum = wa + wb + wc;
        wa /= sum, wb /= sum, wc /= sum;
      }
      coords_[i] = {float(wa * ta.s + wb * tb.s + wc * tc.s), float(wa * ta.u + wb * tb.u + wc * tc.u),
                    float(wa * ta.e + wb * tb.e + wc * tc.e)};
      source_[i] = from;
    }
}

}  // namespace photic::style_detail
