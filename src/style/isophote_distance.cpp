// Distance to the nearest isophote of a brightness grid, and the bilinear
// lookup at stroke points (include/photic/style/thickness.h; the isophote
// scheme of SPEC 5.5, after Goodwin et al. 2007).
//
// Isophotes: marching squares on the cells between four pixel centres, the
// crossings linearly interpolated on the cell edges (exactly on the level
// set for a linear image; chords of it otherwise). Distances: each pixel
// starts from the segments of the cells it is a corner of, then two raster
// passes (down, then up; each row both ways) hand every pixel its
// neighbours' nearest segments: the 8-neighbour sequential EDT's shape
// (8SSEDT), carrying segments instead of offsets, with exact point-to-segment
// distances. Last, each pixel's segment is walked along its isophote to the
// nearest piece for that pixel, which removes the propagation's misses where
// the foot point lies on a piece no neighbour handed on: exact for straight
// isophotes (float storage aside), and on a radial ramp within the chords'
// own error (tests/style/test_thickness_isophote.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "../core/parallel.h"
#include "photic/style/thickness.h"
#include "thickness_checks.h"

namespace photic {

namespace {

// An isophote piece in one cell. Its ends are crossings on grid edges, keyed
// by (edge, level), so the pieces sharing a crossing are neighbours along
// the isophote (kNoKey for the point pieces of one-pixel-wide grids).
constexpr std::uint64_t kNoKey = ~std::uint64_t(0);
struct Segment {
  Vec2 a, b;
  std::uint64_t keyA = kNoKey, keyB = kNoKey;
};

double squaredDistance(Vec2 p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(p - s.a, d) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q = s.a + d * t - p;
  return dot(q, q);
}

Vec2 centre(int x, int y) { return {x + 0.5, y + 0.5}; }

// The crossing of level tau on the edge from centre pa (value va) to pb (vb).
Vec2 crossing(Vec2 pa, double va, Vec2 pb, double vb, double tau) {
  const double t = (tau - va) / (vb - va);
  return pa + (pb - pa) * t;
}

// Marching squares in cell (cx, cy) of a w-wide grid: corners k = 0..3 are
// (x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1), edge k joins corner k to
// k + 1. Each crossing is computed from the edge's first corner in grid
// order, so the two cells sharing an edge find the same point.
void cellSegments(int cx, int cy, int w, const double v[4], int level, int levels, double tau,
                  std::vector<Segment>& out) {
  static constexpr int kFrom[4] = {0, 1, 3, 0}, kTo[4] = {1, 2, 2, 3};  // edges in grid order
  static constexpr int kEdgeX[4] = {0, 1, 0, 0}, kEdgeY[4] = {0, 0, 1, 0}, kEdgeDir[4] = {0, 1, 0, 1};
  const Vec2 c[4] = {centre(cx, cy), centre(cx + 1, cy), centre(cx + 1, cy + 1), centre(cx, cy + 1)};
  bool up[4];
  for (int k = 0; k < 4; ++k) up[k] = v[k] >= tau;
  Vec2 x[4];  // the crossing on edge k, where there is one
  std::uint64_t key[4];
  int edges[4], count = 0;
  for (int k = 0; k < 4; ++k) {
    const int a = kFrom[k], b = kTo[k];
    if (up[a] == up[b]) continue;
    x[k] = crossing(c[a], v[a], c[b], v[b], tau);
    const std::uint64_t edge = 2 * (std::uint64_t(cy + kEdgeY[k]) * std::uint64_t(w) + std::uint64_t(cx + kEdgeX[k]));
    key[k] = (edge + std::uint64_t(kEdgeDir[k])) * std::uint64_t(levels) + std::uint64_t(level);
    edges[count++] = k;
  }
  auto join = [&](int i, int j) { out.push_back({x[i], x[j], key[i], key[j]}); };
  if (count == 2) {
    join(edges[0], edges[1]);
  } else if (count == 4) {
    // A saddle: the cell's mean decides whether corners 0 and 2 connect.
    const bool centreUp = (v[0] + v[1] + v[2] + v[3]) / 4 >= tau;
    if (centreUp == up[0]) {
      join(0, 1);  // round corner 1
      join(2, 3);  // round corner 3
    } else {
      join(3, 0);  // round corner 0
      join(1, 2);  // round corner 2
    }
  }
}

// For every segment the (up to two) segments sharing one of its crossings.
std::vector<std::array<int, 2>> chainNeighbours(const std::vector<Segment>& segments) {
  std::vector<std::pair<std::uint64_t, int>> ends;
  for (int s = 0; s < int(segments.size()); ++s)
    for (std::uint64_t k : {segments[s].keyA, segments[s].keyB})
      if (k != kNoKey) ends.push_back({k, s});
  std::sort(ends.begin(), ends.end());
  std::vector<std::array<int, 2>> out(segments.size(), {-1, -1});
  for (std::size_t i = 0; i + 1 < ends.size(); ++i)
    if (ends[i].first == ends[i + 1].first && ends[i].second != ends[i + 1].second) {
      const int a = ends[i].second, b = ends[i + 1].second;
      out[a][out[a][0] < 0 ? 0 : 1] = b;
      out[b][out[b][0] < 0 ? 0 : 1] = a;
    }
  return out;
}

struct Nearest {
  int segment = -1;
  double d2 = INFINITY, d = INFINITY;
};

}  // namespace

std::vector<float> isophoteDistances(const std::vector<float>& g, int w, int h, int levels) {
  const detail::FieldChecks check("isophote distances");
  if (w < 1 || h < 1) check.fail("size", "must be at least 1 x 1 (got " + std::to_string(w) + " x " + std::to_string(h) + ")");
  if (g.size() != std::size_t(w) * std::size_t(h))
    check.fail("brightness", "has " + std::to_string(g.size()) + " values for " + std::to_string(w) + " x " +
                                 std::to_string(h) + " pixels");
  if (levels < 1 || levels > 255) check.fail("levels", "must be in 1..255 (got " + std::to_string(levels) + ")");
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!std::isfinite(g[i]))
      check.fail("brightness", "is not finite at (" + std::to_string(i % w) + ", " + std::to_string(i / w) + ")");
  const std::vector<double> taus = isophoteLevels(levels);
  auto at = [&](int x, int y) { return double(g[std::size_t(y) * w + x]); };

  // Segments per cell row (rows in parallel, joined in row order), each with
  // the cell it lies in. A one-pixel-wide or -high grid has no cells: its
  // crossings between neighbouring pixels are point segments.
  const bool cellsExist = w > 1 && h > 1;
  const int cellRows = cellsExist ? h - 1 : 1;
  std::vector<std::vector<Segment>> rowSegments(cellRows);
  std::vector<std::vector<int>> rowCells(cellRows);
  detail::parallelFor(std::size_t(cellRows), 8, [&](std::size_t row) {
    const int y = int(row);
    auto& segs = rowSegments[row];
    auto& cells = rowCells[row];
    if (cellsExist) {
      for (int x = 0; x + 1 < w; ++x) {
        const double v[4] = {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)};
        if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0) continue;
        for (int k = 0; k < levels; ++k) {
          const std::size_t before = segs.size();
          cellSegments(x, y, w, v, k, levels, taus[k], segs);
          cells.insert(cells.end(), segs.size() - before, x);
        }
      }
    } else {
      const int n = std::max(w, h);
      for (int k = 0; k + 1 < n; ++k) {
        const Vec2 pa = w > 1 ? centre(k, 0) : centre(0, k), pb = w > 1 ? centre(k + 1, 0) : centre(0, k + 1);
        const double va = g[k], vb = g[k + 1];
        if (va < 0 || vb < 0) continue;
        for (double tau : taus)
          if ((va >= tau) != (vb >= tau)) {
            const Vec2 p = crossing(pa, va, pb, vb, tau);
            segs.push_back({p, p});
            cells.push_back(k);
          }
      }
    }
  });
  std::vector<Segment> segments;
  std::vector<std::pair<int, int>> cellOf;  // (x, row) per segment
  for (int row = 0; row < cellRows; ++row)
    for (std::size_t k = 0; k < rowSegments[row].size(); ++k) {
      segments.push_back(rowSegments[row][k]);
      cellOf.push_back({rowCells[row][k], row});
    }
  const std::vector<std::array<int, 2>> chain = chainNeighbours(segments);

  std::vector<Nearest> best(std::size_t(w) * h);
  auto offer = [&](int x, int y, int s) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    Nearest& b = best[std::size_t(y) * w + x];
    if (b.segment == s) return;
    const double d2 = squaredDistance(centre(x, y), segments[s]);
    if (d2 < b.d2) b = {s, d2, std::sqrt(d2)};
  };
  for (int s = 0; s < int(segments.size()); ++s) {
    const auto [cx, cy] = cellOf[s];
    if (cellsExist) {
      for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) offer(cx + dx, cy + dy, s);
    } else {
      offer(w > 1 ? cx : 0, w > 1 ? 0 : cx, s);
      offer(w > 1 ? cx + 1 : 0, w > 1 ? 0 : cx + 1, s);
    }
  }

  // A neighbour `step` away whose nearest isophote is d_n away cannot hand
  // on anything nearer than d_n - step, so it is skipped when the pixel
  // already has that (most pulls, away from the isophotes).
  auto pull = [&](int x, int y, int nx, int ny, double step) {
    if (nx < 0 || ny < 0 || nx >= w || ny >= h) return;
    const Nearest& n = best[std::size_t(ny) * w + nx];
    if (n.segment < 0 || best[std::size_t(y) * w + x].d <= n.d - step) return;
    offer(x, y, n.segment);
  };
  constexpr double kSide = 1, kDiagonal = 1.4142135623730951;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      pull(x, y, x - 1, y, kSide);
      pull(x, y, x - 1, y - 1, kDiagonal);
      pull(x, y, x, y - 1, kSide);
      pull(x, y, x + 1, y - 1, kDiagonal);
    }
    for (int x = w - 1; x >= 0; --x) pull(x, y, x + 1, y, kSide);
  }
  for (int y = h - 1; y >= 0; --y) {
    for (int x = w - 1; x >= 0; --x) {
      pull(x, y, x + 1, y, kSide);
      pull(x, y, x + 1, y + 1, kDiagonal);
      pull(x, y, x, y + 1, kSide);
      pull(x, y, x - 1, y + 1, kDiagonal);
    }
    for (int x = 0; x < w; ++x) pull(x, y, x - 1, y, kSide);
  }

  // Each pixel's segment walked along its isophote while a neighbouring
  // piece is nearer, so the pixel ends on the piece holding its foot point
  // (exact for a straight isophote) where the passes handed on a piece of
  // the right isophote but not the nearest one.
  const float none = float(std::hypot(double(w), double(h)));
  std::vector<float> out(best.size());
  detail::parallelFor(best.size(), 4096, [&](std::size_t i) {
    int s = best[i].segment;
    if (s < 0) {
      out[i] = none;
      return;
    }
    const Vec2 p = centre(int(i % std::size_t(w)), int(i / std::size_t(w)));
    double d2 = best[i].d2;
    for (bool moved = true; moved;) {
      moved = false;
      for (int next : chain[s])
        if (next >= 0) {
          const double dn = squaredDistance(p, segments[next]);
          if (dn < d2) s = next, d2 = dn, moved = true;
        }
    }
    out[i] = float(std::sqrt(d2));
  });
  return out;
}

std::vector<double> sampleGrid(const std::vector<float>& g, int w, int h, const std::vector<Vec2>& points) {
  const detail::FieldChecks check("grid lookup");
  if (w < 1 || h < 1 || g.size() != std::size_t(w) * std::size_t(h))
    check.fail("grid", "has " + std::to_string(g.size()) + " values for " + std::to_string(w) + " x " +
                           std::to_string(h) + " pixels");
  std::vector<double> out(points.size(), -1.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double u = std::clamp(p.x - 0.5, 0.0, double(w - 1)), v = std::clamp(p.y - 0.5, 0.0, double(h - 1));
    const int x0 = std::min(int(u), std::max(w - 2, 0)), y0 = std::min(int(v), std::max(h - 2, 0));
    const double fx = u - x0, fy = v - y0;
    double sum = 0, weight = 0;
    for (int dy = 0; dy <= 1; ++dy)
      for (int dx = 0; dx <= 1; ++dx) {
        const int x = std::min(x0 + dx, w - 1), y = std::min(y0 + dy, h - 1);
        const double value = g[std::size_t(y) * w + x];
        const double wt = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
        if (!(value >= 0) || !(wt > 0)) continue;  // no surface, or NaN
        sum += wt * value;
        weight += wt;
      }
    if (weight > 0) out[i] = sum / weight;
  }
  return out;
}

}  // namespace photic
