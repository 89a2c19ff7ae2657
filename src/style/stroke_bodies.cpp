// strokeBodies (include/photic/style/modifiers.h): each input through the
// geometry modifiers, the thickness schemes (SPEC 5.5) and the dashes, into
// stroke bodies for the DBSC fit (SPEC 5.4).
#include <algorithm>
#include <cmath>

#include "../core/parallel.h"
#include "photic/style/modifiers.h"
#include "thickness_checks.h"
#include "thickness_noise.h"
#include "thickness_radii.h"

namespace photic {

namespace {

using detail::Track;

constexpr int kRadius = detail::kTrackChannels;  // the radius rides along as one more channel
constexpr double kShortestDash = 1e-6;           // px

// Cuts `length` from both ends; false when nothing is left.
bool removeTips(Track& t, double length) {
  if (t.closed || length <= 0) return true;
  const std::vector<double> s = detail::arcLengths(t.points, false);
  if (s.size() < 2 || s.back() <= 2 * length) return false;
  t = detail::subTrack(t, s, length, s.back() - length);
  return true;
}

// A new point `length` beyond each end, along the chord from the point
// `window` inward to the end point; its attributes those of the end.
void stretchEnds(Track& t, double length, double window) {
  const std::size_t n = t.points.size();
  if (t.closed || length <= 0 || n < 2) return;
  const std::vector<double> s = detail::arcLengths(t.points, false);
  const int in0 = detail::neighboursAt(s, false, 0, window).after;
  const int in1 = detail::neighboursAt(s, false, int(n) - 1, window).before;
  const Vec2 d0 = t.points[0] - t.points[in0], d1 = t.points[n - 1] - t.points[in1];
  if (norm(d1) > 0) {
    t.points.push_back(t.points[n - 1] + d1 * (length / norm(d1)));
    for (auto& c : t.channels)
      if (!c.empty()) c.push_back(c.back());
  }
  if (norm(d0) > 0) {
    t.points.insert(t.points.begin(), t.points[0] + d0 * (length / norm(d0)));
    for (auto& c : t.channels)
      if (!c.empty()) c.insert(c.begin(), c.front());
  }
}

// Jacobi steps of p_i += strength · ((p_{i-1} + p_{i+1}) / 2 - p_i).
void smooth(Track& t, int iterations, double strength) {
  const std::size_t n = t.points.size();
  if (n < 3) return;
  std::vector<Vec2> next = t.points;
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!t.closed && (i == 0 || i + 1 == n)) continue;
      const Vec2 a = t.points[(i + n - 1) % n], b = t.points[(i + 1) % n], p = t.points[i];
      next[i] = p + ((a + b) * 0.5 - p) * strength;
    }
    std::swap(next, t.points);
  }
}

// p_i + amplitude · n(s_i) · N_i, N_i the unit normal of the chord between
// the point's neighbours (one-sided at an open track's ends).
void displace(Track& t, double amplitude, double period, std::uint64_t key) {
  const std::size_t n = t.points.size();
  if (amplitude <= 0 || n < 2) return;
  const std::vector<double> s = detail::arcLengths(t.points, t.closed);
  const detail::StrokeNoise noise(key, period, s.back(), t.closed);
  std::vector<Vec2> out = t.points;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = t.closed ? (i + n - 1) % n : (i > 0 ? i - 1 : 0);
    const std::size_t next = t.closed ? (i + 1) % n : std::min(i + 1, n - 1);
    const Vec2 d = t.points[next] - t.points[prev];
    const double len = norm(d);
    if (!(len > 0)) continue;
    out[i] = t.points[i] + Vec2{-d.y / len, d.x / len} * (amplitude * noise.gradient(s[i]));
  }
  t.points = std::move(out);
}

StrokeBody bodyOf(const Track& t, const ThicknessInput& in, int source, CapStyle cap) {
  StrokeBody body;
  body.points = t.points;
  body.radii = t.channels[kRadius];
  body.closed = t.closed;
  body.cap = cap;
  body.source = source;
  body.type = in.type;
  body.level = in.level;
  return body;
}

// The dash intervals [a, b] along a track of length `total`: the pattern
// from arc length 0, clipped at the end. Round a loop, the piece that
// reaches the start point joins the first dash (b then exceeds total), and
// a loop no longer than the first dash is one interval, the whole loop.
struct Interval {
  double a, b;
};
std::vector<Interval> dashIntervals(const std::vector<DashGap>& pattern, double scale, double total, bool closed) {
  double period = 0;
  for (const auto& p : pattern) period += (p.dash + p.gap) * scale;
  std::vector<Interval> out;
  for (double base = 0; base < total; base += period) {
    double a = base;
    for (const auto& p : pattern) {
      if (a >= total) break;
      const double b = std::min(a + p.dash * scale, total);
      if (b - a >= kShortestDash) out.push_back({a, b});
      a += (p.dash + p.gap) * scale;
    }
  }
  if (closed && out.size() > 1 && out.back().b >= total - kShortestDash) {
    out.back().b = total + out.front().b;
    out.erase(out.begin());
  }
  return out;
}

void appendBodies(const ThicknessInput& in, int source, const ThicknessParameters& params,
                  const StrokeModifiers& mods, const ThicknessContext& context, const detail::ThicknessFrame& frame,
                  std::vector<StrokeBody>& out) {
  const double scale = context.scale;
  Track t;
  t.points = in.points;
  t.channels = {in.depth, in.strength, in.isophoteDistance, in.brightness};
  t.closed = in.closed;
  detail::cleanTrack(t);
  if (t.points.size() < 2) return;
  if (t.points.size() < 3) t.closed = false;  // two points enclose nothing

  if (mods.tipRemove.enabled && !removeTips(t, mods.tipRemove.length * scale)) return;
  if (mods.stretch.enabled) stretchEnds(t, mods.stretch.length * scale, params.window * scale);
  if (mods.smooth.enabled) smooth(t, mods.smooth.iterations, mods.smooth.strength);
  detail::subdivide(t, mods.spacing * scale);
  if (mods.displace.enabled)
    displace(t, mods.displace.amplitude * scale, mods.displace.period * scale,
             detail::drawKey(context.seed, in.id, detail::kDisplacement));
  detail::cleanTrack(t);
  if (t.points.size() < 2) return;

  t.channels.push_back(detail::trackRadii(t, in.id, params, context, frame));
  if (!mods.dash.enabled) {
    out.push_back(bodyOf(t, in, source, mods.cap));
    return;
  }
  const std::vector<double> s = detail::arcLengths(t.points, t.closed);
  const std::vector<Interval> dashes = dashIntervals(mods.dash.pattern, scale, s.back(), t.closed);
  if (t.closed && dashes.size() == 1 && dashes[0].a == 0 && dashes[0].b >= s.back()) {
    out.push_back(bodyOf(t, in, source, mods.cap));  // the first dash is the whole loop
    return;
  }
  for (const Interval& d : dashes) {
    const Track piece = detail::subTrack(t, s, d.a, d.b);
    if (piece.points.size() >= 2) out.push_back(bodyOf(piece, in, source, mods.cap));
  }
}

void checkInput(const ThicknessInput& in, std::size_t index) {
  const detail::FieldChecks check("thickness input " + std::to_string(index));
  const std::pair<const char*, const std::vector<double>*> attributes[] = {
      {"depth", &in.depth}, {"strength", &in.strength}, {"isophoteDistance", &in.isophoteDistance},
      {"brightness", &in.brightness}};
  for (const auto& [name, values] : attributes)
    if (!values->empty() && values->size() != in.points.size())
      check.fail(name, "has " + std::to_string(values->size()) + " values for " + std::to_string(in.points.size()) +
                           " points");
}

}  // namespace

std::vector<StrokeBody> strokeBodies(const std::vector<ThicknessInput>& inputs, const ThicknessParameters& params,
                                     const StrokeModifiers& modifiers, const ThicknessContext& context) {
  validateThicknessParameters(params);
  validateStrokeModifiers(modifiers);
  validateThicknessContext(context);
  for (std::size_t i = 0; i < inputs.size(); ++i) checkInput(inputs[i], i);
  const detail::ThicknessFrame frame = detail::thicknessFrame(inputs, params, context);

  std::vector<std::vector<StrokeBody>> perInput(inputs.size());
  detail::parallelFor(inputs.size(), 16, [&](std::size_t i) {
    appendBodies(inputs[i], int(i), params, modifiers, context, frame, perInput[i]);
  });
  std::vector<StrokeBody> out;
  for (auto& bodies : perInput)
    for (auto& b : bodies) out.push_back(std::move(b));
  return out;
}

}  // namespace photic
