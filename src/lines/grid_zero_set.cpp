// Marching squares and chaining on a texel grid (grid_zero_set.h).
#include "grid_zero_set.h"

namespace photic::detail {

void GridZeroSet::reset(int width, int height) {
  edges = {width, height};
  const int n = width > 0 && height > 0 ? edges.count() : 0;
  t.assign(n, -1.f);
  kept.assign(n, 0);
  cell.assign(width > 1 && height > 1 ? std::size_t(width - 1) * (height - 1) : 0, 0);
}

std::vector<GridChain> traceGridZeroSet(const GridZeroSet& zs) {
  const GridEdges& E = zs.edges;
  std::vector<GridChain> chains;
  if (E.width < 2 || E.height < 2) return chains;
  const int nEdges = E.count();
  // Per edge, the (at most two: one per cell of the edge) edges it is joined to.
  std::vector<std::array<int, 2>> link(nEdges, {-1, -1});
  auto join = [&](int a, int b) {
    if (!zs.kept[a] || !zs.kept[b]) return;  // a line ends at a crossing that is not kept
    link[a][link[a][0] < 0 ? 0 : 1] = b;
    link[b][link[b][0] < 0 ? 0 : 1] = a;
  };
  for (int y = 0; y + 1 < E.height; ++y)
    for (int x = 0; x + 1 < E.width; ++x) {
      const std::uint8_t code = zs.cell[std::size_t(y) * (E.width - 1) + x];
      if (!code) continue;
      // The cell's edges in order round it: below, right, above, left; side i
      // lies between corners i and i+1 (corners (x,y), (x+1,y), (x+1,y+1), (x,y+1)).
      const std::array<int, 4> side = {E.horizontal(x, y), E.vertical(x + 1, y), E.horizontal(x, y + 1),
                                       E.vertical(x, y)};
      std::array<int, 4> crossed{};
      int n = 0;
      for (int e : side)
        if (zs.t[e] >= 0) crossed[n++] = e;
      if (n == 2) {
        join(crossed[0], crossed[1]);
      } else if (n == 4) {
        if (code == 1) {
          // Corners 0 and 2 joined through the centre: corners 1 and 3 are cut off.
          join(side[0], side[1]);
          join(side[2], side[3]);
        } else {
          join(side[3], side[0]);
          join(side[1], side[2]);
        }
      }
    }

  std::vector<std::uint8_t> visited(nEdges, 0);
  auto degree = [&](int e) { return int(link[e][0] >= 0) + int(link[e][1] >= 0); };
  auto walk = [&](int start) {
    GridChain chain;
    int cur = start;
    visited[cur] = 1;
    chain.edges.push_back(cur);
    for (;;) {
      int next = -1;
      for (int n : link[cur])
        if (n >= 0 && !visited[n]) {
          next = n;
          break;
        }
      if (next < 0) break;
      visited[next] = 1;
      chain.edges.push_back(next);
      cur = next;
    }
    chain.closed = degree(start) == 2 && chain.edges.size() > 2 && (link[cur][0] == start || link[cur][1] == start);
    chains.push_back(std::move(chain));
  };
  for (int e = 0; e < nEdges; ++e)
    if (!visited[e] && degree(e) == 1) walk(e);
  for (int e = 0; e < nEdges; ++e)
    if (!visited[e] && degree(e) == 2) walk(e);
  return chains;
}

}  // namespace photic::detail
