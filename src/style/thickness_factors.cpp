// The thickness schemes' factors along one track (SPEC 5.5; the formulas are
// in include/photic/style/thickness.h, the reasons in docs/thickness.md).
#include <algorithm>
#include <cmath>

#include "thickness_noise.h"
#include "thickness_radii.h"

namespace photic::detail {

namespace {

constexpr double kDegree = M_PI / 180;

// The attribute at point i, or NaN where the input has none.
double channelAt(const Track& track, int channel, std::size_t i) {
  const auto& c = track.channels[channel];
  return c.empty() ? NAN : c[i];
}

double taperShape(const TaperThickness& taper, double u) {
  switch (taper.shape) {
    case TaperShape::Linear: return u;
    case TaperShape::Smooth: return u * u * (3 - 2 * u);
    case TaperShape::Power: return std::pow(u, taper.exponent);
  }
  return u;
}

// The along-stroke curve at t (constant beyond its ends).
double curveAt(const std::vector<CurvePoint>& curve, double t) {
  if (t <= curve.front().t) return curve.front().factor;
  for (std::size_t k = 1; k < curve.size(); ++k)
    if (t <= curve[k].t) {
      const double w = (t - curve[k - 1].t) / (curve[k].t - curve[k - 1].t);
      return curve[k - 1].factor + w * (curve[k].factor - curve[k - 1].factor);
    }
  return curve.back().factor;
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Menger curvature: 1 / the radius of the circle through a, b, c (0 for
// collinear or coincident points).
double mengerCurvature(Vec2 a, Vec2 b, Vec2 c) {
  const double den = norm(b - a) * norm(c - b) * norm(c - a);
  return den > 0 ? 2 * std::abs(cross(b - a, c - a)) / den : 0;
}

// The curvature at point i from the points `h` away on either side; at an
// open track's end, from the end point and the next two points inward.
double curvatureAt(const Track& track, const std::vector<double>& s, int i, double h) {
  const auto& p = track.points;
  Neighbours nb = neighboursAt(s, track.closed, i, h);
  int a = nb.before, b = i, c = nb.after;
  if (a == b) {
    b = c;
    c = neighboursAt(s, track.closed, b, h).after;
  } else if (c == b) {
    b = a;
    a = neighboursAt(s, track.closed, b, h).before;
  }
  if (a == b || b == c || a == c) return 0;
  return mengerCurvature(p[a], p[b], p[c]);
}

// The tangent's angle at point i (radians, counter-clockwise on a y-down
// screen), from the chord between its neighbours `h` away.
double tangentAngle(const Track& track, const std::vector<double>& s, int i, double h) {
  const Neighbours nb = neighboursAt(s, track.closed, i, h);
  const Vec2 d = track.points[nb.after] - track.points[nb.before];
  return std::atan2(-d.y, d.x);
}

}  // namespace

ThicknessFrame thicknessFrame(const std::vector<ThicknessInput>& inputs, const ThicknessParameters& params,
                              const ThicknessContext& context) {
  ThicknessFrame frame;
  frame.nearDepth = context.nearDepth;
  frame.farDepth = context.farDepth;
  if (params.depth.enabled && params.depth.range == DepthRange::Strokes) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& in : inputs)
      for (double d : in.depth)
        if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    frame.nearDepth = std::isfinite(lo) ? lo : 0;
    frame.farDepth = std::isfinite(hi) ? hi : 0;
  }
  frame.strengthReference = params.strength.reference;
  if (params.strength.enabled && params.strength.reference == 0) {
    std::vector<double> all;
    for (const auto& in : inputs)
      for (double v : in.strength)
        if (std::isfinite(v)) all.push_back(v);
    if (!all.empty()) {
      const auto mid = all.begin() + all.size() / 2;
      std::nth_element(all.begin(), mid, all.end());
      frame.strengthReference = *mid;
    }
  }
  return frame;
}

std::vector<double> trackRadii(const Track& track, std::uint64_t id, const ThicknessParameters& P,
                               const ThicknessContext& context, const ThicknessFrame& frame) {
  const std::size_t n = track.points.size();
  const std::vector<double> s = arcLengths(track.points, track.closed);
  const double L = s.empty() ? 0 : s.back(), scale = context.scale, h = P.window * scale;
  const double W = P.constant.enabled ? P.constant.width : 1;
  std::vector<double> w(n, W);

  if (P.random.enabled) {
    const double u = uniformDraw(drawKey(context.seed, id, kRandomStroke), 0);
    const double perStroke = 1 + P.random.strokeAmplitude * (2 * u - 1);
    const StrokeNoise along(drawKey(context.seed, id, kRandomAlong), P.random.period * scale, L, track.closed);
    for (std::size_t i = 0; i < n; ++i) w[i] *= perStroke * (1 + P.random.alongAmplitude * along.value(s[i]));
  }
  if (P.depth.enabled) {
    const double range = frame.farDepth - frame.nearDepth;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = channelAt(track, kDepth, i);
      if (!std::isfinite(d)) continue;
      const double t = range > 0 ? std::clamp((d - frame.nearDepth) / range, 0.0, 1.0) : 0.5;
      w[i] *= P.depth.maxFactor + (P.depth.minFactor - P.depth.maxFactor) * t;
    }
  }
  if (P.curvature.enabled && L > 0) {
    const double rho = P.curvature.radius * scale;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = std::min(rho * curvatureAt(track, s, int(i), h), 1.0);
      w[i] *= 1 + (P.curvature.bendFactor - 1) * u;
    }
  }
  if (P.strength.enabled && frame.strengthReference > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v = channelAt(track, kStrength, i);
      if (std::isfinite(v))
        w[i] *= std::clamp(v / frame.strengthReference, P.strength.minFactor, P.strength.maxFactor);
    }
  }
  if (P.isophote.enabled) {
    const double ref = P.isophote.referenceDistance * scale;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = channelAt(track, kIsophoteDistance, i), b = channelAt(track, kBrightness, i);
      if (!(std::isfinite(d) && d >= 0)) continue;
      const bool bright = std::isfinite(b) && b >= 0 && b >= P.isophote.threshold;
      w[i] *= bright ? P.isophote.minFactor : std::clamp(d / ref, P.isophote.minFactor, P.isophote.maxFactor);
    }
  }
  if (P.taper.enabled && !track.closed && L > 0) {
    double a = P.taper.startLength * scale, b = P.taper.endLength * scale;
    if (a + b > L) {
      const double shrink = L / (a + b);
      a *= shrink;
      b *= shrink;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double fa = a > 0 ? taperShape(P.taper, std::min(s[i] / a, 1.0)) : 1;
      const double fb = b > 0 ? taperShape(P.taper, std::min((L - s[i]) / b, 1.0)) : 1;
      w[i] *= fa * fb;
    }
  }
  if (P.alongStroke.enabled && L > 0)
    for (std::size_t i = 0; i < n; ++i) w[i] *= curveAt(P.alongStroke.curve, s[i] / L);
  if (P.calligraphy.enabled && L > 0) {
    const double pen = P.calligraphy.penAngle * kDegree;
    for (std::size_t i = 0; i < n; ++i) {
      const double phi = tangentAngle(track, s, int(i), h);
      w[i] *= P.calligraphy.minFactor +
              (P.calligraphy.maxFactor - P.calligraphy.minFactor) * std::abs(std::sin(phi - pen));
    }
  }
  if (P.noise.enabled) {
    const StrokeNoise noise(drawKey(context.seed, id, kThicknessNoise), P.noise.period * scale, L, track.closed);
    for (std::size_t i = 0; i < n; ++i) w[i] *= std::max(0.0, 1 + P.noise.amplitude / W * noise.gradient(s[i]));
  }

  const double floor = P.minRadius * scale;
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = 0.5 * scale * w[i];
    r[i] = std::isfinite(v) ? std::max(floor, v) : floor;
  }
  return r;
}

}  // namespace photic::detail
