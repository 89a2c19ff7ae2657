#include "seam_join.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <nanoflann.hpp>

namespace photic::detail {

namespace {

// End s of line i: 0 the front, 1 the back.
struct End {
  int line = -1, side = 0;
  Vec3 point, outward;  // outward: the direction the line would go on in
};

End endOf(const std::vector<Polyline>& lines, int i, int side) {
  const auto& v = lines[std::size_t(i)].vertices;
  const std::size_t n = v.size();
  End e{i, side, side ? v[n - 1].position : v[0].position, {}};
  e.outward = normalized(side ? v[n - 1].position - v[n - 2].position : v[0].position - v[1].position);
  return e;
}

struct EndCloud {
  const std::vector<End>& ends;
  std::size_t kdtree_get_point_count() const { return ends.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    const Vec3& p = ends[i].point;
    return d == 0 ? p.x : d == 1 ? p.y : p.z;
  }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using EndTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, EndCloud>, EndCloud, 3>;

struct Pair {
  double distance;
  int a, b;  // indices into the ends
  bool operator<(const Pair& o) const { return distance < o.distance || (distance == o.distance && (a < o.a || (a == o.a && b < o.b))); }
};

}  // namespace

std::size_t joinAtSeams(std::vector<Polyline>& lines, const std::vector<int>& chart, double reach) {
  std::vector<End> ends;
  for (int i = 0; i < int(lines.size()); ++i)
    if (!lines[std::size_t(i)].closed && lines[std::size_t(i)].vertices.size() >= 2)
      for (int side : {0, 1}) ends.push_back(endOf(lines, i, side));
  if (ends.size() < 2) return 0;
  const EndCloud cloud{ends};
  EndTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  // Candidate pairs: other charts' ends within reach, heading toward each
  // other (cos of the angle between one outward tangent and the other's
  // reverse above cos 60°).
  std::vector<Pair> pairs;
  std::vector<std::pair<std::uint32_t, double>> found;
  for (std::size_t a = 0; a < ends.size(); ++a) {
    const double query[3] = {ends[a].point.x, ends[a].point.y, ends[a].point.z};
    found.clear();
    tree.radiusSearch(query, reach * reach, found, nanoflann::SearchParams());
    for (const auto& r : found) {
      const std::size_t b = r.first;
      if (b <= a || ends[a].line == ends[b].line) continue;
      if (chart[std::size_t(ends[a].line)] == chart[std::size_t(ends[b].line)]) continue;
      if (dot(ends[a].outward, ends[b].outward) > -0.5) continue;
      pairs.push_back({std::sqrt(r.second), int(a), int(b)});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  // partner[end]: the end it is joined to, -1 none.
  std::vector<int> partner(ends.size(), -1);
  std::size_t joins = 0;
  for (const Pair& p : pairs)
    if (partner[std::size_t(p.a)] < 0 && partner[std::size_t(p.b)] < 0) {
      partner[std::size_t(p.a)] = p.b, partner[std::size_t(p.b)] = p.a;
      ++joins;
    }
  if (joins == 0) return 0;
  // endIndex[line][side] → index into ends (lines without ends: -1).
  std::vector<std::array<int, 2>> endIndex(lines.size(), {-1, -1});
  for (std::size_t e = 0; e < ends.size(); ++e) endIndex[std::size_t(ends[e].line)][std::size_t(ends[e].side)] = int(e);
  std::vector<std::uint8_t> used(lines.size(), 0);
  std::vector<Polyline> out;
  // Walks from line i entering at side `in` (its vertices then run from
  // `in` to the other end), appending to `into`, until a free end or back
  // at `start`.
  auto walk = [&](int i, int in, int start, Polyline& into) {
    while (true) {
      used[std::size_t(i)] = 1;
      auto& v = lines[std::size_t(i)].vertices;
      if (in == 1) std::reverse(v.begin(), v.end());
      into.vertices.insert(into.vertices.end(), v.begin(), v.end());
      const int leave = endIndex[std::size_t(i)][std::size_t(1 - in)];
      const int next = partner[std::size_t(leave)];
      if (next < 0) return;
      const int j = ends[std::size_t(next)].line;
      if (j == start) {
        into.closed = true;
        return;
      }
      i = j, in = ends[std::size_t(next)].side;
    }
  };
  for (int i = 0; i < int(lines.size()); ++i) {
    if (used[std::size_t(i)]) continue;
    const auto& idx = endIndex[std::size_t(i)];
    if (idx[0] < 0) {  // closed, or too short to join
      out.push_back(std::move(lines[std::size_t(i)]));
      used[std::size_t(i)] = 1;
      continue;
    }
    // Start at a free end of the chain this line is in, if it has one.
    const bool frontFree = partner[std::size_t(idx[0])] < 0, backFree = partner[std::size_t(idx[1])] < 0;
    if (!frontFree && !backFree) continue;  // inside a chain or a loop: reached from elsewhere
    Polyline joined;
    walk(i, frontFree ? 0 : 1, i, joined);
    out.push_back(std::move(joined));
  }
  // Loops: every line of the chain has both ends joined.
  for (int i = 0; i < int(lines.size()); ++i) {
    if (used[std::size_t(i)]) continue;
    Polyline loop;
    walk(i, 0, i, loop);
    out.push_back(std::move(loop));
  }
  lines = std::move(out);
  return joins;
}

}  // namespace photic::detail
