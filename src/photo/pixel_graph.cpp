// buildGraph (pixel_graph.h): a framed copy of the map, corners cleared and
// gaps bridged in raster order, then the m-neighbours of every pixel.
#include "pixel_graph.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>

namespace photic::detail {

namespace {

// The 8-neighbour offsets clockwise from north in a frame of row length W;
// a diagonal step lists the two 4-neighbours it shares with the pixel
// (m-adjacency drops the diagonal when either is set).
struct Step {
  int offset, shared1, shared2;
};
std::array<Step, 8> steps(int W) {
  return {{{-W, 0, 0}, {-W + 1, -W, 1}, {1, 0, 0}, {W + 1, 1, W},
           {W, 0, 0}, {W - 1, W, -1}, {-1, 0, 0}, {-W - 1, -1, -W}}};
}

// Clears the corner pixels of staircases, in raster order: a pixel whose
// only m-neighbours are two perpendicular 4-neighbours, with the pixel
// diagonally between them clear. Its two neighbours become diagonal
// m-neighbours, so connectivity is kept, and a diagonal edge becomes an
// 8-connected path (length √2 per step) instead of a 4-connected one
// (length 2 per diagonal step, 41 % too long). `cells`: the framed
// positions of the map's pixels, in raster order.
void clearStaircaseCorners(std::vector<std::uint8_t>& on, int W, const std::vector<std::size_t>& cells) {
  const std::array<Step, 8> s = steps(W);
  for (std::size_t q : cells) {
    int four = 0, others = 0, first = -1, second = -1;
    for (int k = 0; k < 8; ++k) {
      const Step& st = s[std::size_t(k)];
      if (!on[std::size_t(std::ptrdiff_t(q) + st.offset)]) continue;
      if (st.shared1 == 0) {
        (four++ == 0 ? first : second) = k;
      } else if (!on[std::size_t(std::ptrdiff_t(q) + st.shared1)] && !on[std::size_t(std::ptrdiff_t(q) + st.shared2)]) {
        ++others;
      }
    }
    if (four != 2 || others != 0 || second - first == 4) continue;  // not two perpendicular 4-neighbours only
    // The diagonal between them: between N (0) and W (6) it is NW (7).
    const int between = second - first == 2 ? first + 1 : 7;
    if (on[std::size_t(std::ptrdiff_t(q) + s[std::size_t(between)].offset)]) continue;
    on[q] = 0;
  }
}

// The m-neighbours of pixel q of the framed map.
int mNeighbours(const std::vector<std::uint8_t>& on, const std::array<Step, 8>& s, std::size_t q, std::size_t* out) {
  int n = 0;
  for (const Step& st : s) {
    const std::size_t r = std::size_t(std::ptrdiff_t(q) + st.offset);
    if (!on[r]) continue;
    const auto at = [&](int offset) { return on[std::size_t(std::ptrdiff_t(q) + offset)] != 0; };
    if (st.shared1 != 0 && (at(st.shared1) || at(st.shared2))) continue;
    out[n++] = r;
  }
  return n;
}

// Whether t is within `steps` m-steps of e (a breadth-first search).
bool nearAlongEdges(const std::vector<std::uint8_t>& on, const std::array<Step, 8>& s, std::size_t e, std::size_t t,
                    int steps) {
  std::vector<std::size_t> seen{e}, frontier{e}, next;
  std::size_t nb[8];
  for (int k = 0; k < steps && !frontier.empty(); ++k) {
    next.clear();
    for (std::size_t q : frontier)
      for (int i = 0, n = mNeighbours(on, s, q, nb); i < n; ++i) {
        if (nb[i] == t) return true;
        if (std::find(seen.begin(), seen.end(), nb[i]) == seen.end()) {
          seen.push_back(nb[i]);
          next.push_back(nb[i]);
        }
      }
    std::swap(frontier, next);
  }
  return false;
}

// Fills single missing pixels after free ends, in raster order: for an end
// pixel e (one m-neighbour), the nearest edge pixel t two pixels away
// (Chebyshev) whose midpoint m is clear, such that m would have e and t as
// its only m-neighbours and t is not e's own edge within a few steps. That
// joins the ends Canny leaves one pixel short of a junction or a sharp
// corner, whatever their directions (frame of two pixels). `cells` are the
// map's pixels in raster order; the filled ones are appended to `filled`.
void bridgeOnePixelGaps(std::vector<std::uint8_t>& on, int W, const std::vector<std::size_t>& cells,
                        std::vector<std::size_t>& filled) {
  const std::array<Step, 8> s = steps(W);
  std::size_t nb[8];
  for (std::size_t e : cells) {
    if (!on[e] || mNeighbours(on, s, e, nb) != 1) continue;
    std::size_t best = 0, bestMid = 0;
    int bestD2 = 9;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != 2 || dx * dx + dy * dy >= bestD2) continue;
        const std::size_t t = std::size_t(std::ptrdiff_t(e) + dy * W + dx);
        // The midpoint, rounded towards e on odd offsets.
        const std::size_t m = std::size_t(std::ptrdiff_t(e) + (dy / 2) * W + dx / 2);
        if (!on[t] || on[m]) continue;
        on[m] = 1;
        const int n = mNeighbours(on, s, m, nb);
        const bool joins = n == 2 && ((nb[0] == e && nb[1] == t) || (nb[0] == t && nb[1] == e));
        on[m] = 0;
        if (!joins || nearAlongEdges(on, s, e, t, 8)) continue;
        best = t;
        bestMid = m;
        bestD2 = dx * dx + dy * dy;
      }
    if (best != 0) {
      on[bestMid] = 1;
      filled.push_back(bestMid);
    }
  }
}

}  // namespace

PixelGraph buildGraph(const std::vector<std::uint8_t>& edge, int width, int height, bool bridgeGaps) {
  // A frame of two background pixels spares the bounds tests.
  const int W = width + 4;
  std::vector<std::uint8_t> on(std::size_t(W) * std::size_t(height + 4), 0);
  std::vector<std::size_t> cells;  // framed positions of the edge pixels, raster order
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = edge.data() + std::size_t(y) * std::size_t(width);
    for (int x = 0; x < width; ++x)
      if (row[x]) {
        cells.push_back(std::size_t(y + 2) * std::size_t(W) + std::size_t(x + 2));
        on[cells.back()] = 1;
      }
  }
  clearStaircaseCorners(on, W, cells);
  std::vector<std::size_t> filled;
  if (bridgeGaps) bridgeOnePixelGaps(on, W, cells, filled);
  std::erase_if(cells, [&](std::size_t q) { return !on[q]; });
  std::sort(filled.begin(), filled.end());
  std::vector<std::size_t> kept(cells.size() + filled.size());
  std::merge(cells.begin(), cells.end(), filled.begin(), filled.end(), kept.begin());

  // Written at edge pixels only and read only where `on` is set, so it needs
  // no filling.
  std::unique_ptr<int[]> id(new int[on.size()]);
  PixelGraph g;
  g.width = width;
  g.pixel.reserve(kept.size());
  for (std::size_t q : kept) {
    id[q] = g.size();
    g.pixel.push_back(int(q / std::size_t(W) - 2) * width + int(q % std::size_t(W) - 2));
  }
  const std::array<Step, 8> s = steps(W);
  std::size_t nb[8];
  g.start.reserve(kept.size() + 1);
  g.start.push_back(0);
  for (std::size_t q : kept) {
    for (int i = 0, n = mNeighbours(on, s, q, nb); i < n; ++i) g.neighbour.push_back(id[nb[i]]);
    g.start.push_back(int(g.neighbour.size()));
  }
  return g;
}

}  // namespace photic::detail
