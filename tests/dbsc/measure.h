// Measurements of outlines and meshes shared by the DBSC tests (SPEC §5.2,
// §5.3): exact Bézier areas, closedness, mesh areas, and the topology
// (components and holes) of a rasterised region.
#pragma once
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "curves.h"
#include "photic/dbsc/outline.h"

namespace photic::test {

inline Vec2 bezierAt(const CubicBezier& b, double f) {
  const double g = 1 - f;
  return (g * g * g) * b.p0 + (3 * g * g * f) * b.p1 + (3 * g * f * f) * b.p2 + (f * f * f) * b.p3;
}

// Green's theorem on a closed cubic path, exact: ½∮(x dy - y dx) per segment
// is (6 P0×P1 + 3 P0×P2 + P0×P3 + 3 P1×P2 + 3 P1×P3 + 6 P2×P3) / 20.
inline double pathArea(const std::vector<CubicBezier>& path) {
  double a = 0;
  for (const CubicBezier& b : path)
    a += (6 * cross(b.p0, b.p1) + 3 * cross(b.p0, b.p2) + cross(b.p0, b.p3) + 3 * cross(b.p1, b.p2) +
          3 * cross(b.p1, b.p3) + 6 * cross(b.p2, b.p3)) / 20;
  return a;
}

inline bool closedAndContinuous(const std::vector<CubicBezier>& path) {
  if (path.empty() || !(path.back().p3 == path.front().p0)) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!(path[i].p0 == path[i - 1].p3)) return false;
  return true;
}

inline double meshArea(const StrokeMesh& m, double* smallest = nullptr) {
  double total = 0, least = 1e300;
  for (std::size_t i = 0; i + 2 < m.triangles.size(); i += 3) {
    const Vec2 a = m.positions[std::size_t(m.triangles[i])], b = m.positions[std::size_t(m.triangles[i + 1])],
               c = m.positions[std::size_t(m.triangles[i + 2])];
    const double area = 0.5 * cross(b - a, c - a);
    total += area;
    least = std::min(least, area);
  }
  if (smallest) *smallest = least;
  return total;
}

// 4-connected components of filled cells, and of empty cells not touching
// the grid's border (holes).
struct Topology {
  int filledComponents = 0, holes = 0, filledCells = 0;
};

inline Topology gridTopology(const std::vector<char>& filled, int w, int h) {
  Topology out;
  std::vector<char> seen(filled.size(), 0);
  for (int start = 0; start < w * h; ++start) {
    if (seen[std::size_t(start)]) continue;
    const char kind = filled[std::size_t(start)];
    bool border = false;
    std::vector<int> stack{start};
    seen[std::size_t(start)] = 1;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const int x = k % w, y = k / w;
      out.filledCells += kind;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) border = true;
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const int q = n[1] * w + n[0];
        if (!seen[std::size_t(q)] && filled[std::size_t(q)] == kind) {
          seen[std::size_t(q)] = 1;
          stack.push_back(q);
        }
      }
    }
    if (kind) ++out.filledComponents;
    else if (!border) ++out.holes;
  }
  return out;
}

// A grid of about `resolution` cells across the points' bounding box (two
// cells of margin); cell (x, y) has its centre at lo + ((x + ½), (y + ½))·cell.
struct Grid {
  Vec2 lo;
  double cell = 1;
  int w = 0, h = 0;
  std::vector<char> filled;
  Vec2 centre(int x, int y) const { return lo + Vec2{(x + 0.5) * cell, (y + 0.5) * cell}; }
};

inline Grid makeGrid(const std::vector<Vec2>& extent, int resolution) {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (Vec2 p : extent) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  Grid g;
  g.cell = std::max(hi.x - lo.x, hi.y - lo.y) / resolution;
  g.lo = lo - Vec2{2 * g.cell, 2 * g.cell};
  g.w = int((hi.x - g.lo.x) / g.cell) + 3;
  g.h = int((hi.y - g.lo.y) / g.cell) + 3;
  g.filled.assign(std::size_t(g.w * g.h), 0);
  return g;
}

// The mesh's cells: a cell centre inside some triangle (either orientation).
inline Topology rasterTopology(const StrokeMesh& m, int resolution) {
  Grid g = makeGrid(m.positions, resolution);
  for (std::size_t i = 0; i + 2 < m.triangles.size(); i += 3) {
    const Vec2 v[3] = {m.positions[std::size_t(m.triangles[i])], m.positions[std::size_t(m.triangles[i + 1])],
                       m.positions[std::size_t(m.triangles[i + 2])]};
    const int x0 = int((std::min({v[0].x, v[1].x, v[2].x}) - g.lo.x) / g.cell),
              x1 = int((std::max({v[0].x, v[1].x, v[2].x}) - g.lo.x) / g.cell),
              y0 = int((std::min({v[0].y, v[1].y, v[2].y}) - g.lo.y) / g.cell),
              y1 = int((std::max({v[0].y, v[1].y, v[2].y}) - g.lo.y) / g.cell);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 p = g.centre(x, y);
        const double e0 = cross(v[1] - v[0], p - v[0]), e1 = cross(v[2] - v[1], p - v[1]), e2 = cross(v[0] - v[2], p - v[2]);
        if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) g.filled[std::size_t(y * g.w + x)] = 1;
      }
  }
  return gridTopology(g.filled, g.w, g.h);
}

// Closed polylines filled by the nonzero (evenOdd false) or even-odd rule,
// scanline by scanline through the cell centres.
inline Topology rasterTopology(const std::vector<std::vector<Vec2>>& polys, int resolution, bool evenOdd) {
  std::vector<Vec2> all;
  for (const std::vector<Vec2>& p : polys) all.insert(all.end(), p.begin(), p.end());
  Grid g = makeGrid(all, resolution);
  for (int y = 0; y < g.h; ++y) {
    const double py = g.centre(0, y).y;
    std::vector<std::pair<double, int>> crossings;  // x and winding step
    for (const std::vector<Vec2>& poly : polys)
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        if ((a.y <= py) == (b.y <= py)) continue;
        crossings.push_back({a.x + (py - a.y) / (b.y - a.y) * (b.x - a.x), b.y > a.y ? 1 : -1});
      }
    std::sort(crossings.begin(), crossings.end());
    int w = 0;
    std::size_t c = 0;
    for (int x = 0; x < g.w; ++x) {
      const double px = g.centre(x, y).x;
      while (c < crossings.size() && crossings[c].first < px) w += crossings[c++].second;
      g.filled[std::size_t(y * g.w + x)] = evenOdd ? (w % 2 != 0) : (w != 0);
    }
  }
  return gridTopology(g.filled, g.w, g.h);
}

// Contours flattened to polylines (32 points per Bézier).
inline std::vector<std::vector<Vec2>> flatten(const std::vector<BezierContour>& contours) {
  std::vector<std::vector<Vec2>> out;
  for (const BezierContour& c : contours) {
    std::vector<Vec2> poly;
    for (const CubicBezier& b : c)
      for (int k = 0; k < 32; ++k) poly.push_back(bezierAt(b, k / 32.0));
    out.push_back(poly);
  }
  return out;
}

// Shoelace area of closed polylines (signed, summed).
inline double polygonArea(const std::vector<std::vector<Vec2>>& polys) {
  double a = 0;
  for (const std::vector<Vec2>& poly : polys)
    for (std::size_t i = 0; i < poly.size(); ++i) a += 0.5 * cross(poly[i], poly[(i + 1) % poly.size()]);
  return a;
}

}  // namespace photic::test
