// Linking the pixels of a Canny edge map into chains (link_chains.h,
// docs/photo.md "Linking"). Everything here is sequential and walks pixels
// in raster order, so the result depends on the map alone.
#include "link_chains.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <tuple>
#include <utility>

#include "pixel_graph.h"

namespace photic::detail {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;
// The longest branch between two junctions that still makes them one: two
// pixels between them.
constexpr int kJunctionLinkPixels = 4;

// Junctions: pixels of degree > 2, touching ones grouped (cluster −1: none).
std::vector<int> junctionClusters(const PixelGraph& g, int& count) {
  std::vector<int> cluster(std::size_t(g.size()), -1);
  std::vector<int> stack;
  count = 0;
  for (int id = 0; id < g.size(); ++id) {
    if (g.degree(id) <= 2 || cluster[std::size_t(id)] >= 0) continue;
    cluster[std::size_t(id)] = count;
    stack.assign(1, id);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      for (int n : g.neighbours(p))
        if (g.degree(n) > 2 && cluster[std::size_t(n)] < 0) {
          cluster[std::size_t(n)] = count;
          stack.push_back(n);
        }
    }
    ++count;
  }
  return cluster;
}

// A piece of a chain: pixel ids; its end k (0: front, 1: back) is end index
// 2 · piece + k in the arrays below.
struct Piece {
  std::vector<int> ids;
  bool live = true;
};

// The branches between junctions and ends, and the loops without either
// (closed pieces, appended to `loops`).
std::vector<Piece> traceBranches(const PixelGraph& g, const std::vector<int>& cluster, std::vector<Piece>& loops) {
  std::vector<char> visited(std::size_t(g.size()), 0);  // pixels of degree 2 already in a piece
  // From `from` through degree-2 pixels, starting with `first`, to the first
  // pixel of another degree (or back to a visited one, which closes a loop).
  const auto follow = [&](int from, int first) {
    std::vector<int> ids{from, first};
    int prev = from, cur = first;
    while (g.degree(cur) == 2) {
      visited[std::size_t(cur)] = 1;
      const std::span<const int> nb = g.neighbours(cur);
      const int next = nb[0] == prev ? nb[1] : nb[0];
      if (g.degree(next) == 2 && visited[std::size_t(next)]) break;  // a loop back to its first pixel
      ids.push_back(next);
      prev = cur;
      cur = next;
    }
    return ids;
  };
  std::vector<Piece> branches;
  for (int id = 0; id < g.size(); ++id) {
    if (g.degree(id) == 2) continue;
    for (int n : g.neighbours(id)) {
      if (cluster[std::size_t(id)] >= 0 && cluster[std::size_t(n)] == cluster[std::size_t(id)]) continue;
      if (g.degree(n) == 2) {
        if (!visited[std::size_t(n)]) branches.push_back({follow(id, n)});
      } else if (id < n) {
        branches.push_back({{id, n}});
      }
    }
  }
  for (int id = 0; id < g.size(); ++id)
    if (g.degree(id) == 2 && !visited[std::size_t(id)]) {
      visited[std::size_t(id)] = 1;
      loops.push_back({follow(id, g.neighbours(id)[0])});  // ends on the pixel before `id`
    }
  return branches;
}

int endPixel(const Piece& p, int side) { return side == 0 ? p.ids.front() : p.ids.back(); }

// Junctions joined by a branch of at most maxPixels pixels are one junction
// (Canny often splits where edges meet into two three-way junctions a pixel
// or two apart); the joining branch is dropped, and chains through the
// junction step across it. Renumbers `cluster` in order of first pixel.
void mergeCloseJunctions(std::vector<int>& cluster, int& clusters, std::vector<Piece>& branches, int maxPixels) {
  std::vector<int> parent(static_cast<std::size_t>(clusters));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int c) {
    while (parent[std::size_t(c)] != c) c = parent[std::size_t(c)] = parent[std::size_t(parent[std::size_t(c)])];
    return c;
  };
  for (Piece& b : branches) {
    const int c0 = cluster[std::size_t(endPixel(b, 0))], c1 = cluster[std::size_t(endPixel(b, 1))];
    if (c0 < 0 || c1 < 0 || c0 == c1 || b.ids.size() > std::size_t(maxPixels)) continue;
    b.live = false;
    const int r0 = root(c0), r1 = root(c1);
    if (r0 != r1) parent[std::size_t(std::max(r0, r1))] = std::min(r0, r1);
  }
  std::vector<int> renumbered(static_cast<std::size_t>(clusters), -1);
  int count = 0;
  for (int& c : cluster) {
    if (c < 0) continue;
    int& r = renumbered[std::size_t(root(c))];
    if (r < 0) r = count++;
    c = r;
  }
  clusters = count;
}

// Unit direction from the end pixel of `side` into the piece, measured
// `reach` pixels along it (fewer on a short piece).
std::pair<double, double> inwardDirection(const PixelGraph& g, const Piece& p, int side, int reach) {
  const int n = int(p.ids.size());
  const int k = std::min(reach, n - 1);
  const int a = side == 0 ? p.ids.front() : p.ids.back();
  const int b = side == 0 ? p.ids[std::size_t(k)] : p.ids[std::size_t(n - 1 - k)];
  const double dx = g.x(b) - g.x(a), dy = g.y(b) - g.y(a);
  const double len = std::hypot(dx, dy);
  return len > 0 ? std::pair{dx / len, dy / len} : std::pair{0.0, 0.0};
}

// Cuts spurs: a branch from a junction to a free end, shorter than the
// minimum; also a short branch from a junction back to itself. Shortest first,
// and never so many that a junction keeps fewer than two branch ends.
void cutSpurs(const PixelGraph& g, const std::vector<int>& cluster, int clusters, std::vector<Piece>& branches,
              int minPixels) {
  std::vector<int> ends(std::size_t(clusters), 0);
  std::vector<std::tuple<std::size_t, int, int, int>> candidates;  // size, branch, junction, ends it holds
  for (int b = 0; b < int(branches.size()); ++b) {
    const Piece& p = branches[std::size_t(b)];
    if (!p.live) continue;
    const int c0 = cluster[std::size_t(endPixel(p, 0))], c1 = cluster[std::size_t(endPixel(p, 1))];
    for (int c : {c0, c1})
      if (c >= 0) ++ends[std::size_t(c)];
    if (p.ids.size() >= std::size_t(minPixels)) continue;
    const bool free0 = g.degree(endPixel(p, 0)) == 1, free1 = g.degree(endPixel(p, 1)) == 1;
    if (c0 >= 0 && free1) candidates.emplace_back(p.ids.size(), b, c0, 1);
    else if (c1 >= 0 && free0) candidates.emplace_back(p.ids.size(), b, c1, 1);
    else if (c0 >= 0 && c0 == c1) candidates.emplace_back(p.ids.size(), b, c0, 2);
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [size, b, c, held] : candidates)
    if (ends[std::size_t(c)] - held >= 2) {
      branches[std::size_t(b)].live = false;
      ends[std::size_t(c)] -= held;
    }
}

// Good continuation through the junctions: partner[end] is the end it joins
// (−1: none). Sets freeEnd for ends that touch nothing any more.
void pairAtJunctions(const PixelGraph& g, const std::vector<int>& cluster, int clusters,
                     const std::vector<Piece>& branches, const LinkParameters& params, std::vector<int>& partner,
                     std::vector<char>& freeEnd) {
  std::vector<std::vector<int>> at(static_cast<std::size_t>(clusters));
  partner.assign(2 * branches.size(), -1);
  freeEnd.assign(2 * branches.size(), 0);
  for (int b = 0; b < int(branches.size()); ++b) {
    if (!branches[std::size_t(b)].live) continue;
    for (int side = 0; side < 2; ++side) {
      const int px = endPixel(branches[std::size_t(b)], side);
      if (cluster[std::size_t(px)] >= 0) at[std::size_t(cluster[std::size_t(px)])].push_back(2 * b + side);
      else freeEnd[std::size_t(2 * b + side)] = g.degree(px) == 1;
    }
  }
  const double maxTurn = params.maxTurnDegrees * kDegree;
  for (const std::vector<int>& ends : at) {
    if (ends.size() == 1) freeEnd[std::size_t(ends[0])] = 1;
    if (ends.size() == 2) {
      partner[std::size_t(ends[0])] = ends[1];
      partner[std::size_t(ends[1])] = ends[0];
    }
    if (ends.size() < 3) continue;
    // Turning angle from branch i into branch j: between −u_i (arriving)
    // and u_j (leaving), u the directions away from the junction.
    std::vector<std::pair<double, double>> u;
    for (int e : ends) u.push_back(inwardDirection(g, branches[std::size_t(e / 2)], e % 2, params.tangentPixels));
    std::vector<std::tuple<double, int, int>> pairs;
    for (int i = 0; i < int(ends.size()); ++i)
      for (int j = i + 1; j < int(ends.size()); ++j) {
        const double c = -(u[std::size_t(i)].first * u[std::size_t(j)].first +
                           u[std::size_t(i)].second * u[std::size_t(j)].second);
        const double turn = std::acos(std::clamp(c, -1.0, 1.0));
        if (turn <= maxTurn) pairs.emplace_back(turn, i, j);
      }
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [turn, i, j] : pairs) {
      const int a = ends[std::size_t(i)], b = ends[std::size_t(j)];
      if (partner[std::size_t(a)] >= 0 || partner[std::size_t(b)] >= 0) continue;
      partner[std::size_t(a)] = b;
      partner[std::size_t(b)] = a;
    }
  }
}

// Pieces strung together along partner links: each walk lists (piece,
// reversed) in order; closed when it comes back to where it started.
struct Walk {
  std::vector<std::pair<int, bool>> steps;
  bool closed = false;
};

std::vector<Walk> walkPartners(const std::vector<Piece>& pieces, const std::vector<int>& partner) {
  std::vector<Walk> walks;
  std::vector<char> used(pieces.size(), 0);
  for (int p = 0; p < int(pieces.size()); ++p) {
    if (!pieces[std::size_t(p)].live || used[std::size_t(p)]) continue;
    // Back to the start of an open string (or once round a closed one).
    int entry = 2 * p;
    Walk w;
    while (partner[std::size_t(entry)] >= 0) {
      const int previousExit = partner[std::size_t(entry)];
      if (previousExit / 2 == p) {
        w.closed = true;
        entry = 2 * p;
        break;
      }
      entry = previousExit ^ 1;
    }
    const int first = entry / 2;
    while (true) {
      const int piece = entry / 2;
      used[std::size_t(piece)] = 1;
      w.steps.emplace_back(piece, (entry & 1) == 1);
      const int next = partner[std::size_t(entry ^ 1)];
      if (next < 0 || next / 2 == first || used[std::size_t(next / 2)]) break;
      entry = next;
    }
    walks.push_back(std::move(w));
  }
  return walks;
}

// The pixel ids of a walk, a pixel shared by consecutive pieces (a junction
// pixel) kept once; a closed walk does not repeat its first pixel.
Piece joinWalk(const Walk& w, const std::vector<Piece>& pieces) {
  Piece out;
  for (const auto& [piece, reversed] : w.steps) {
    const std::vector<int>& ids = pieces[std::size_t(piece)].ids;
    const std::size_t before = out.ids.size();
    if (reversed) out.ids.insert(out.ids.end(), ids.rbegin(), ids.rend());
    else out.ids.insert(out.ids.end(), ids.begin(), ids.end());
    if (before > 0 && out.ids[before - 1] == out.ids[before]) out.ids.erase(out.ids.begin() + std::ptrdiff_t(before));
  }
  if (w.closed && out.ids.size() > 1 && out.ids.front() == out.ids.back()) out.ids.pop_back();
  return out;
}

// Joins free chain ends across small gaps (link_chains.h); returns the
// chains strung together by the joins, and which of them are closed.
std::vector<Piece> linkGaps(const PixelGraph& g, std::vector<Piece> chains, const std::vector<char>& freeEnd,
                            const LinkParameters& params, std::vector<char>& closed) {
  const double r = params.gapPixels;
  const double minCos = std::cos(params.maxTurnDegrees * kDegree);
  // A uniform grid of r-sized cells over the free ends.
  struct End {
    int end;
    double x, y, ux, uy;  // position, and the direction out of the chain
    long long cell;
  };
  std::vector<End> ends;
  const long long columns = (g.width + int(r)) / std::max(1, int(r)) + 2;
  for (int e = 0; e < int(2 * chains.size()); ++e) {
    if (!freeEnd[std::size_t(e)]) continue;
    const Piece& c = chains[std::size_t(e / 2)];
    const int px = endPixel(c, e % 2);
    const auto [ix, iy] = inwardDirection(g, c, e % 2, params.tangentPixels);
    const double x = g.x(px), y = g.y(px);
    ends.push_back({e, x, y, -ix, -iy, (long long)(y / r) * columns + (long long)(x / r)});
  }
  std::vector<std::size_t> order(ends.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(ends[a].cell, ends[a].end) < std::pair(ends[b].cell, ends[b].end);
  });
  const auto firstInCell = [&](long long cell) {
    return std::lower_bound(order.begin(), order.end(), cell,
                            [&](std::size_t i, long long c) { return ends[i].cell < c; });
  };
  std::vector<std::tuple<double, int, int>> candidates;  // distance, end a, end b
  for (const End& a : ends)
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx)
        for (auto it = firstInCell(a.cell + dy * columns + dx);
             it != order.end() && ends[*it].cell == a.cell + dy * columns + dx; ++it) {
          const End& b = ends[*it];
          if (b.end <= a.end) continue;
          const double vx = b.x - a.x, vy = b.y - a.y, d = std::hypot(vx, vy);
          if (d > r || d == 0) continue;
          if (a.end / 2 == b.end / 2 && chains[std::size_t(a.end / 2)].ids.size() < std::size_t(4 * r)) continue;
          if ((a.ux * vx + a.uy * vy) < minCos * d || -(b.ux * vx + b.uy * vy) < minCos * d) continue;
          candidates.emplace_back(d, a.end, b.end);
        }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> partner(2 * chains.size(), -1);
  for (const auto& [d, a, b] : candidates) {
    if (partner[std::size_t(a)] >= 0 || partner[std::size_t(b)] >= 0) continue;
    partner[std::size_t(a)] = b;
    partner[std::size_t(b)] = a;
  }
  std::vector<Piece> joined;
  closed.clear();
  for (const Walk& w : walkPartners(chains, partner)) {
    joined.push_back(joinWalk(w, chains));
    closed.push_back(w.closed);
  }
  return joined;
}

// The canonical form of link_chains.h, in image pixel indices.
PixelChain canonical(const PixelGraph& g, const Piece& p, bool closed) {
  PixelChain c;
  c.closed = closed;
  for (int id : p.ids) c.pixels.push_back(g.pixel[std::size_t(id)]);
  std::vector<int>& px = c.pixels;
  if (closed) {
    std::rotate(px.begin(), std::min_element(px.begin(), px.end()), px.end());
    if (px.size() > 2 && px[1] > px.back()) std::reverse(px.begin() + 1, px.end());
  } else if (px.front() > px.back()) {
    std::reverse(px.begin(), px.end());
  }
  return c;
}

}  // namespace

std::vector<PixelChain> linkEdgePixels(const std::vector<std::uint8_t>& edge, int width, int height,
                                       const LinkParameters& params) {
  const PixelGraph g = buildGraph(edge, width, height, params.linkGaps);
  int clusters = 0;
  std::vector<int> cluster = junctionClusters(g, clusters);
  std::vector<Piece> loops;
  std::vector<Piece> branches = traceBranches(g, cluster, loops);
  mergeCloseJunctions(cluster, clusters, branches, kJunctionLinkPixels);
  cutSpurs(g, cluster, clusters, branches, params.minChainPixels);
  std::vector<int> partner;
  std::vector<char> freeBranchEnd;
  pairAtJunctions(g, cluster, clusters, branches, params, partner, freeBranchEnd);

  // Chains through the junctions; ends free where their branch's end is.
  std::vector<Piece> open;
  std::vector<char> freeEnd;
  std::vector<PixelChain> out;
  for (const Walk& w : walkPartners(branches, partner)) {
    Piece chain = joinWalk(w, branches);
    if (w.closed) {
      loops.push_back(std::move(chain));
      continue;
    }
    const auto [firstPiece, firstReversed] = w.steps.front();
    const auto [lastPiece, lastReversed] = w.steps.back();
    freeEnd.push_back(freeBranchEnd[std::size_t(2 * firstPiece + (firstReversed ? 1 : 0))]);
    freeEnd.push_back(freeBranchEnd[std::size_t(2 * lastPiece + (lastReversed ? 0 : 1))]);
    open.push_back(std::move(chain));
  }
  std::vector<char> closed(open.size(), 0);
  if (params.linkGaps && params.gapPixels > 0) open = linkGaps(g, std::move(open), freeEnd, params, closed);
  for (std::size_t i = 0; i < open.size(); ++i)
    if (open[i].ids.size() >= std::size_t(params.minChainPixels)) out.push_back(canonical(g, open[i], closed[i]));
  for (const Piece& l : loops)
    if (l.ids.size() >= std::size_t(params.minChainPixels)) out.push_back(canonical(g, l, l.ids.size() > 2));
  std::sort(out.begin(), out.end(), [](const PixelChain& a, const PixelChain& b) { return a.pixels < b.pixels; });
  return out;
}

}  // namespace photic::detail
