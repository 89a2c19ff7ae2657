// The arc-length operations on stroke tracks (stroke_track.h).
#include "stroke_track.h"

#include <algorithm>
#include <cmath>

namespace photic::detail {

namespace {

constexpr double kCoincident = 1e-9;  // px: points this close are one point

// The point and channel values at arc length x, in segment [i, i + 1]
// (indices modulo n, for the closing segment of a loop).
void appendAt(const Track& in, const std::vector<double>& s, std::size_t i, double x, Track& out) {
  const std::size_t n = in.points.size(), j = (i + 1) % n;
  const double len = s[i + 1] - s[i];
  const double t = len > 0 ? std::clamp((x - s[i]) / len, 0.0, 1.0) : 0.0;
  out.points.push_back(in.points[i] * (1 - t) + in.points[j] * t);
  for (std::size_t c = 0; c < in.channels.size(); ++c)
    if (!in.channels[c].empty()) out.channels[c].push_back(in.channels[c][i] * (1 - t) + in.channels[c][j] * t);
}

void appendVertex(const Track& in, std::size_t i, Track& out) {
  out.points.push_back(in.points[i]);
  for (std::size_t c = 0; c < in.channels.size(); ++c)
    if (!in.channels[c].empty()) out.channels[c].push_back(in.channels[c][i]);
}

// The segment holding arc length x: the last i with s[i] <= x, at most the
// last segment's start.
std::size_t segmentOf(const std::vector<double>& s, double x) {
  const auto it = std::upper_bound(s.begin(), s.end(), x);
  const std::size_t i = it == s.begin() ? 0 : std::size_t(it - s.begin()) - 1;
  return std::min(i, s.size() - 2);
}

// An empty track with `in`'s channels, room for `points` points.
Track emptyLike(const Track& in, std::size_t points) {
  Track out;
  out.points.reserve(points);
  out.channels.resize(in.channels.size());
  for (std::size_t c = 0; c < in.channels.size(); ++c)
    if (!in.channels[c].empty()) out.channels[c].reserve(points);
  return out;
}

}  // namespace

std::vector<double> arcLengths(const std::vector<Vec2>& p, bool closed) {
  std::vector<double> s(p.empty() ? 0 : p.size() + (closed ? 1 : 0), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + norm(p[i % p.size()] - p[i - 1]);
  return s;
}

Neighbours neighboursAt(const std::vector<double>& s, bool closed, int i, double h) {
  const int n = closed ? int(s.size()) - 1 : int(s.size());
  if (!closed) {
    int b = i, a = i;
    while (b > 0 && s[i] - s[b] < h) --b;
    while (a < n - 1 && s[a] - s[i] < h) ++a;
    return {b, a};
  }
  const double loop = s[n];
  // Steps round the loop, never more than half of it (nor n / 2 points), so
  // the two neighbours stay on their own sides.
  auto back = [&](int j) { return j <= i ? s[i] - s[j] : s[i] + loop - s[j]; };
  auto ahead = [&](int j) { return j >= i ? s[j] - s[i] : s[j] + loop - s[i]; };
  int b = i, a = i;
  for (int k = 0; k < n / 2 && back(b) < h && back((b - 1 + n) % n) <= loop / 2; ++k) b = (b - 1 + n) % n;
  for (int k = 0; k < n / 2 && ahead(a) < h && ahead((a + 1) % n) <= loop / 2; ++k) a = (a + 1) % n;
  return {b, a};
}

Track subTrack(const Track& in, const std::vector<double>& s, double a, double b) {
  Track out = emptyLike(in, 0);
  const std::size_t n = in.points.size();
  if (n < 2 || s.size() < 2) return out;
  const double total = s.back();
  // Reads the loop twice over: vertex k of the second round is k % n at
  // arc length s[k % n] + total.
  const std::size_t rounds = in.closed ? 2 : 1;
  auto arcOf = [&](std::size_t k) { return k < s.size() ? s[k] : s[k - (s.size() - 1)] + total; };
  const std::size_t last = rounds * (s.size() - 1);  // the last vertex index of the unrolled track
  auto appendPoint = [&](double x) {
    const std::size_t round = (in.closed && x > total) ? 1 : 0;
    const double local = x - double(round) * total;
    appendAt(in, s, segmentOf(s, local), local, out);
  };
  appendPoint(a);
  for (std::size_t k = 1; k < last; ++k) {
    const double x = arcOf(k);
    if (x <= a + kCoincident) continue;
    if (x >= b - kCoincident) break;
    appendVertex(in, k % n, out);
  }
  appendPoint(b);
  return out;
}

void subdivide(Track& track, double spacing) {
  const std::size_t n = track.points.size();
  if (n < 2 || !(spacing > 0)) return;
  const std::size_t segments = track.closed ? n : n - 1;
  const std::vector<double> s = arcLengths(track.points, track.closed);
  // (less a hair, so a length of exactly k spacings is k parts, not k + 1)
  auto partsOf = [&](double len) { return int(std::min(1e6, std::ceil(len / spacing - 1e-9))); };
  bool split = false;  // no segment to split: nothing to copy
  for (std::size_t i = 0; i < segments && !split; ++i) split = partsOf(s[i + 1] - s[i]) > 1;
  if (!split) return;
  Track out = emptyLike(track, n + std::size_t(s.back() / spacing) + 1);
  out.closed = track.closed;
  for (std::size_t i = 0; i < segments; ++i) {
    appendVertex(track, i, out);
    const double len = s[i + 1] - s[i];
    const int parts = partsOf(len);
    for (int k = 1; k < parts; ++k) appendAt(track, s, i, s[i] + len * k / parts, out);
  }
  if (!track.closed) appendVertex(track, n - 1, out);
  track = std::move(out);
}

void cleanTrack(Track& track) {
  Track out = emptyLike(track, track.points.size());
  out.closed = track.closed;
  for (std::size_t i = 0; i < track.points.size(); ++i) {
    const Vec2 p = track.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!out.points.empty() && norm(p - out.points.back()) <= kCoincident) continue;
    appendVertex(track, i, out);
  }
  if (out.closed && out.points.size() > 1 && norm(out.points.back() - out.points.front()) <= kCoincident) {
    out.points.pop_back();
    for (auto& c : out.channels)
      if (!c.empty()) c.pop_back();
  }
  track = std::move(out);
}

}  // namespace photic::detail
