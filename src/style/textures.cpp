// The media textures (SPEC §5.6, dissertation fig. 6.15): procedural alpha
// maps over a stroke's (s, u), s the arc length, seeded per stroke. Lengths
// below are pixels of a 1024-wide drawing (divided by ctx.scale first), so a
// texture looks the same at every size. docs/media.md shows them.
#include "textures.h"

#include <algorithm>
#include <cmath>

#include "noise.h"

namespace photic::style_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Frame {
  double s, u, rho, along;  // along: s / length in [0, 1]
  double widthRef;          // the stroke's width at 1024 wide
  double height;            // the paper under the pixel
};

Frame frameOf(const MarkContext& ctx, const TextureCoords& c, int px, int py) {
  Frame f;
  f.s = c.s / ctx.scale;
  f.u = std::clamp(double(c.u), -1.0, 1.0);
  f.rho = std::min(1.0, std::sqrt(double(c.u) * c.u + double(c.e) * c.e));
  f.along = ctx.length > 0 ? std::clamp(c.s / ctx.length, 0.0, 1.0) : 0.0;
  f.widthRef = std::max(2 * ctx.radius / ctx.scale, 0.5);
  f.height = paperHeightAtPixel(*ctx.paper, px, py, ctx.scale);
  return f;
}

// Which bristle of `count` across the brush a point at u lies under, and
// where in it (0..1): the partition wavers slowly along s and its bristles
// differ in width, so neither streaks nor ridges look ruled.
struct Bristle {
  int index;
  double within;
};
Bristle bristleAt(std::uint64_t seed, double u, double s, int count) {
  const double across = (u + 1) / 2 + 0.5 / count * (valueNoise(hashOf(seed, 20), s / 30) - 0.5);
  const double pos = std::clamp(across, 0.0, 0.999999) * count;
  const double warped = pos + 0.35 * (valueNoise(hashOf(seed, 21), pos) - 0.5);
  const double clamped = std::clamp(warped, 0.0, count - 1e-6);
  return {int(clamped), clamped - std::floor(clamped)};
}

// Dry brush: the brush's width split into bristles, each with its own paint
// load, painting a streak along s that skips where the bristle runs dry: a
// bristle paints where its noise along s is above a dryness that grows
// towards the end of the stroke and towards its edges (and with less
// pressure), with skips shared by all bristles where the brush lifts. The
// paper's valleys take a little less paint.
MarkSample dryBrush(const MarkContext& ctx, const Frame& f) {
  const int count = std::clamp(int(std::lround(f.widthRef / 2.2)), 4, 24);
  const Bristle b = bristleAt(ctx.seed, f.u, f.s, count);
  const std::uint64_t bs = hashOf(ctx.seed, b.index);
  const double load = 0.5 + 0.5 * hash01(bs, 1);
  const double wavelength = 6 + 14 * hash01(bs, 2);
  const double ink = 0.75 * valueNoise(bs, f.s / wavelength) + 0.25 * valueNoise(hashOf(bs, 3), f.s / 2);
  const double lift = valueNoise(hashOf(ctx.seed, 4), f.s / 35) - 0.5;
  const double dryness = 0.05 + 0.6 * f.along * f.along + 0.35 * (f.rho * f.rho) * (f.rho * f.rho) +
                         0.25 * (1 - ctx.pressure) + 0.25 * lift;
  const double paints = smoothstep(dryness - 0.06, dryness + 0.06, ink * (0.55 + 0.45 * load) + 0.12);
  const double profile = 0.85 + 0.15 * std::sin(kPi * b.within);
  return {paints * profile * (0.7 + 0.3 * load) * (0.8 + 0.2 * f.height), 1, 0};
}

// Wet brush (watercolour): a thin, soft interior and a darker fringe where
// the pigment pools at the wet edge, the flow varying slowly along s and the
// pigment settling in the paper's valleys (granulation). Densities add up
// where strokes overlap (Compositing::Add).
MarkSample wetBrush(const MarkContext& ctx, const Frame& f) {
  const double fringe = smoothstep(0.55, 0.93, f.rho) * (1 - 0.35 * smoothstep(0.95, 1.0, f.rho));
  const double body = 0.30 + 0.32 * fringe;
  const double flow = 0.8 + 0.4 * valueNoise(ctx.seed, f.s / 40);
  const double granulation = 1.1 - 0.2 * f.height;
  return {std::clamp(body * flow * granulation, 0.0, 1.0), 1, 0};
}

// Thick brush (oil, impasto): opaque paint whose bristles leave ridges along
// s: grooves a little darker, ridge tops catching a highlight, ridges of
// uneven width and height wandering slowly across; the edge slightly ragged.
MarkSample thickBrush(const MarkContext& ctx, const Frame& f) {
  const int count = std::clamp(int(std::lround(f.widthRef / 3)), 3, 14);
  const Bristle b = bristleAt(hashOf(ctx.seed, 5), f.u, f.s, count);
  const double top = std::sin(kPi * b.within);
  const double amplitude = 0.4 + 0.6 * hash01(hashOf(ctx.seed, 1), b.index);
  const double ragged = f.rho + 0.08 * (valueNoise(hashOf(ctx.seed, 2), f.s / 2.5) - 0.5);
  return {1 - smoothstep(0.93, 1.0, ragged), 1 - 0.18 * (1 - top) * amplitude,
          0.12 * std::pow(top, 8) * amplitude};
}

// Charcoal: like a very soft pencil, graphite-like deposit on the paper's
// peaks, but with its own streaks along s (the stick's grain) and a pressure
// that fades softly towards the edge rather than the pencil's linear 0.2.
MarkSample charcoal(const MarkContext& ctx, const Frame& f) {
  const double pressure = ctx.pressure * (1 - 0.75 * smoothstep(0.45, 1.0, f.rho));
  const double streak = valueNoise(ctx.seed, f.s / 4, (f.u + 1) / 2 * f.widthRef / 0.7);
  const double tooth = 0.5 * f.height + 0.5 * streak;
  const double contact = std::clamp((tooth - (1 - 0.6 * std::sqrt(pressure))) / 0.25, 0.0, 1.0);
  return {0.95 * (0.3 + 0.7 * pressure) * contact, 1, 0};
}

}  // namespace

MarkSample sampleMark(const MarkContext& ctx, const TextureCoords& c, int px, int py) {
  if (ctx.medium == Medium::Ink) return {};
  const Frame f = frameOf(ctx, c, px, py);
  switch (ctx.medium) {
    case Medium::DryBrush: return dryBrush(ctx, f);
    case Medium::WetBrush: return wetBrush(ctx, f);
    case Medium::ThickBrush: return thickBrush(ctx, f);
    case Medium::Charcoal: return charcoal(ctx, f);
    case Medium::Pencil: return {pencilMark(f.height, ctx.pressure, f.rho, ctx.grade), 1, 0};
    case Medium::Ink: break;
  }
  return {};
}

}  // namespace photic::style_detail
