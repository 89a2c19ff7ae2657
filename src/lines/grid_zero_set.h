// Internal: the zero set of a scalar sampled on a regular texel grid, by
// marching squares, chained into polylines (SPEC 1.6; the grid analogue of
// the mesh tracer's face pass, lines/trace.h). The geometry-image PELs
// (pel_geometry_image.cpp) fill it; tests fill it directly.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace photic::detail {

// The edges of a width × height grid of texels (row-major, t = y·width + x).
// Horizontal edges join (x, y)–(x+1, y), ids y·(width−1) + x; vertical edges
// join (x, y)–(x, y+1), ids after all horizontal ones. Cell (x, y) has the
// texels (x, y), (x+1, y), (x+1, y+1), (x, y+1) as corners. A crossing on an
// edge is one record shared by the edge's two cells, so chaining through it
// is exact.
struct GridEdges {
  int width = 0, height = 0;

  int horizontalCount() const { return height * (width - 1); }
  int count() const { return horizontalCount() + (height - 1) * width; }
  int horizontal(int x, int y) const { return y * (width - 1) + x; }
  int vertical(int x, int y) const { return horizontalCount() + y * width + x; }
  // The edge's texels (a, b), a the lower index: a crossing at t lies at (1−t)·a + t·b.
  std::array<int, 2> ends(int e) const {
    if (e < horizontalCount()) {
      const int y = e / (width - 1), x = e % (width - 1);
      return {y * width + x, y * width + x + 1};
    }
    const int v = e - horizontalCount();
    return {v, v + width};
  }
};

struct GridZeroSet {
  GridEdges edges;
  // Per edge: where the scalar changes sign, t = a/(a − b) (zeroCrossing,
  // lines/trace.h, zero counting as positive); < 0 where it does not.
  std::vector<float> t;
  // Per edge: the crossing belongs to the line (for PELs: a maximum, in the
  // chart's own texels). A segment is drawn when both its crossings are kept.
  std::vector<std::uint8_t> kept;
  // Per cell ((width−1)·(height−1), row-major): 0 = a corner lacks the
  // scalar (no segment); otherwise cellCode of its corner values, which says
  // how a cell with four crossings (a saddle) is split.
  std::vector<std::uint8_t> cell;

  void reset(int width, int height);
};

// The code of a valid cell with corner values h0..h3 at (x, y), (x+1, y),
// (x+1, y+1), (x, y+1): 1 when the bilinear centre value (their mean) has
// the sign of h0 and h2, so that diagonal's corners are joined through the
// centre; 2 when it has the sign of h1 and h3.
inline std::uint8_t cellCode(double h0, double h1, double h2, double h3) {
  const double centre = 0.25 * (h0 + h1 + h2 + h3);
  return (centre >= 0) == (h0 >= 0) ? 1 : 2;
}

// A chain of kept crossings, by edge id, in order along the line.
struct GridChain {
  std::vector<int> edges;
  bool closed = false;
};

// Marching squares: in each valid cell, two sign changes are joined by one
// segment; four (a saddle) by two segments that keep the corners of the
// centre's sign connected, so segments never cross; an odd count (possible
// only where two functions meet, pel_geometry_image.cpp) joins none.
// Segments whose two crossings are kept are chained through shared edges:
// open chains from their ends (edges with one segment) in edge order, then
// the closed loops, so the result depends only on the input.
std::vector<GridChain> traceGridZeroSet(const GridZeroSet& zeroSet);

}  // namespace photic::detail
