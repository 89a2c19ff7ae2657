// Media rendering of DBSC strokes (SPEC §5.6): names, the compositing rules
// and the tiled renderer.
#include "photic/style/media.h"

#include <algorithm>
#include <cmath>

#include "../core/number_text.h"
#include "../core/parallel.h"
#include "noise.h"
#include "stroke_raster.h"
#include "style_util.h"
#include "textures.h"

namespace photic {

namespace {

using detail::numberText;
using namespace style_detail;

constexpr const char* kMediumNames[] = {"ink", "dry-brush", "wet-brush", "thick-brush", "charcoal", "pencil"};
constexpr int kTile = 64;  // pixels per tile side: a tile's buffers stay in cache
constexpr double kMaxCoordinate = 1e6;  // pixels, for control disk centres and radii

double unitClamp(double v) { return v > 0 ? std::min(v, 1.0) : 0.0; }
Vec3 unitClamp(Vec3 c) { return {unitClamp(c.x), unitClamp(c.y), unitClamp(c.z)}; }
double luminance(Vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// The alpha-weighted mix of two straight colours, (wa ca + wb cb) / (wa + wb).
MediaPixel mix(Vec3 ca, double wa, Vec3 cb, double wb, double alpha, Vec3 fallback) {
  const double w = wa + wb;
  if (!(w > 0) || !(alpha > 0)) return {fallback, 0};
  return {(wa / w) * ca + (wb / w) * cb, alpha};
}

void checkUnit(const std::string& what, double v) {
  if (!(v >= 0 && v <= 1)) throw ParameterError(what + ": " + numberText(v) + " (must be in [0, 1])");
}

void validateOptions(const MediaOptions& o) {
  checkImageSize("media image", o.width, o.height);
  if (!(o.scale > 0 && std::isfinite(o.scale)))
    throw ParameterError("media scale: " + numberText(o.scale) + " (must be > 0 and finite)");
  if (!(o.tolerance > 0 && std::isfinite(o.tolerance)))
    throw ParameterError("media tolerance: " + numberText(o.tolerance) + " (must be > 0 and finite)");
  if (!(o.jitter >= 0 && o.jitter <= 64))
    throw ParameterError("media jitter: " + numberText(o.jitter) + " (must be in [0, 64] pixels)");
  if (o.paper) validatePaper(*o.paper, "media paper");
}

void validateStroke(const MediaStroke& s, std::size_t i) {
  const std::string what = "media stroke " + std::to_string(i);
  const int medium = static_cast<int>(s.medium), grade = static_cast<int>(s.grade);
  if (medium < 0 || medium > static_cast<int>(Medium::Pencil))
    throw ParameterError(what + ": medium " + std::to_string(medium) + " is not a Medium");
  if (grade < 0 || grade >= kPencilGradeCount)
    throw ParameterError(what + ": grade " + std::to_string(grade) + " is not a PencilGrade");
  checkUnit(what + " opacity", s.opacity);
  checkUnit(what + " pressure", s.pressure);
  for (double c : {s.colour.x, s.colour.y, s.colour.z}) checkUnit(what + " colour", c);
  try {
    validate(s.curve);
  } catch (const ParameterError& e) {
    throw ParameterError(what + ": " + e.what());
  }
  // Far beyond any image: texture coordinates in float and tile indices in
  // int stay exact well inside this.
  for (std::size_t j = 0; j < s.curve.disks.size(); ++j) {
    const Disk& d = s.curve.disks[j];
    if (!(std::abs(d.centre.x) <= kMaxCoordinate && std::abs(d.centre.y) <= kMaxCoordinate &&
          d.radius <= kMaxCoordinate))
      throw ParameterError(what + ": control disk " + std::to_string(j) + " (" + numberText(d.centre.x) + ", " +
                           numberText(d.centre.y) + "; " + numberText(d.radius) + ") lies beyond " +
                           numberText(kMaxCoordinate) + " pixels");
  }
}

const Paper& defaultPaper() {
  static const Paper paper = proceduralPaper("smooth", 1);
  return paper;
}

// A triangle of a stroke, in the order the strokes are drawn.
struct TileEntry {
  int stroke, triangle;
};

// The stroke's marks over the tile's pixels [tx0, tx1) × [ty0, ty1), drawn
// into acc (the tile's pixels, row-major). With jitter d > 0 pixel p shows
// the stroke at p + δ(p), δ uniform in [−d, d]² from the stroke's seed: the
// coverage bilinear between the four pixels round p + δ, the coordinates of
// the most weighted of them that is covered.
void shadeStroke(const StrokeTile& tile, const MarkContext& ctx, const MediaStroke& stroke, double jitter, int tx0,
                 int ty0, int tx1, int ty1, std::vector<MediaPixel>& acc) {
  const Compositing rule = compositingOf(stroke.medium);
  const int margin = jitter > 0 ? int(std::ceil(jitter)) + 1 : 0;
  const int x0 = std::max(tx0, tile.minX() - margin), x1 = std::min(tx1 - 1, tile.maxX() + margin);
  const int y0 = std::max(ty0, tile.minY() - margin), y1 = std::min(ty1 - 1, tile.maxY() + margin);
  const std::uint64_t jitterSeed = hashOf(ctx.seed, 0x6a177e5);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      double k = 0;
      const TextureCoords* coords = nullptr;
      if (jitter > 0) {
        const std::uint64_t h = hashOf(jitterSeed, x, y);
        const double qx = x + 0.5 + jitter * (2 * unit(h) - 1) - 0.5;
        const double qy = y + 0.5 + jitter * (2 * hash01(h, 1) - 1) - 0.5;
        const int ix = int(std::floor(qx)), iy = int(std::floor(qy));
        const double fx = qx - ix, fy = qy - iy;
        double best = -1;
        for (int j = 0; j < 4; ++j) {
          const int cx = ix + (j & 1), cy = iy + (j >> 1);
          const double w = ((j & 1) ? fx : 1 - fx) * ((j >> 1) ? fy : 1 - fy), c = tile.coverage(cx, cy);
          k += w * c;
          if (c > 0 && w > best) best = w, coords = &tile.coords(cx, cy);
        }
      } else if (tile.mask(x, y)) {
        k = tile.coverage(x, y);
        coords = &tile.coords(x, y);
      }
      if (!coords || !(k > 0)) continue;
      const MarkSample m = sampleMark(ctx, *coords, x, y);
      const MediaPixel mark{stroke.colour * m.shade + Vec3{m.highlight, m.highlight, m.highlight},
                            m.alpha * stroke.opacity};
      MediaPixel& dst = acc[std::size_t(y - ty0) * kTile + std::size_t(x - tx0)];
      dst = compositePixel(rule, dst, mark, k);
    }
}

}  // namespace

std::string toString(Medium medium) {
  const int i = static_cast<int>(medium);
  return i >= 0 && i <= static_cast<int>(Medium::Pencil) ? kMediumNames[i] : "ink";
}

Medium mediumFromString(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(Medium::Pencil); ++i)
    if (name == kMediumNames[i]) return static_cast<Medium>(i);
  throw ParameterError("medium: unknown '" + name +
                       "' (expected one of ink, dry-brush, wet-brush, thick-brush, charcoal, pencil)");
}

std::string toString(Compositing rule) {
  switch (rule) {
    case Compositing::Over: return "over";
    case Compositing::Replace: return "replace";
    case Compositing::Add: return "add";
    case Compositing::Min: return "min";
  }
  return "over";
}

Compositing compositingOf(Medium medium) {
  switch (medium) {
    case Medium::Ink: return Compositing::Over;
    case Medium::ThickBrush: return Compositing::Replace;
    case Medium::WetBrush: return Compositing::Add;
    case Medium::DryBrush:
    case Medium::Charcoal:
    case Medium::Pencil: return Compositing::Min;
  }
  return Compositing::Over;
}

MediaPixel compositePixel(Compositing rule, const MediaPixel& below, const MediaPixel& mark, double coverage) {
  const Vec3 C = unitClamp(below.colour), c = unitClamp(mark.colour);
  const double A = unitClamp(below.alpha), a = unitClamp(mark.alpha), k = unitClamp(coverage);
  const double alpha = k * a;
  switch (rule) {
    case Compositing::Over: {
      const double out = alpha + A * (1 - alpha);
      return mix(c, alpha, C, (1 - alpha) * A, out, C);
    }
    case Compositing::Replace: return mix(c, k * a, C, (1 - k) * A, k * a + (1 - k) * A, C);
    case Compositing::Add: return mix(C, A, c, alpha, std::min(1.0, A + alpha), C);
    case Compositing::Min:
      if (1 - alpha * (1 - luminance(c)) < 1 - A * (1 - luminance(C))) return {c, alpha};
      return {C, A};
  }
  return {C, A};
}

RasterImage renderMedia(const std::vector<MediaStroke>& strokes, const MediaOptions& options) {
  validateOptions(options);
  for (std::size_t i = 0; i < strokes.size(); ++i) validateStroke(strokes[i], i);
  const Paper& paper = options.paper ? *options.paper : defaultPaper();
  const double jitter = options.jitter * options.scale;
  const int margin = jitter > 0 ? int(std::ceil(jitter)) + 1 : 0;

  std::vector<PreparedStroke> prepared(strokes.size());
  detail::parallelFor(strokes.size(), 1,
                      [&](std::size_t i) { prepared[i] = prepareStroke(strokes[i].curve, options.tolerance); });

  // Each triangle goes to every tile its box (grown by the jitter's reach)
  // meets, strokes in order, so a tile draws them in the drawing's order.
  const int tilesX = (options.width + kTile - 1) / kTile, tilesY = (options.height + kTile - 1) / kTile;
  std::vector<std::vector<TileEntry>> bins(std::size_t(tilesX) * std::size_t(tilesY));
  for (std::size_t i = 0; i < prepared.size(); ++i) {
    const PreparedStroke& p = prepared[i];
    for (std::size_t t = 0; t * 3 < p.triangles.size(); ++t) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int v = 0; v < 3; ++v) {
        const Vec2 q = p.positions[std::size_t(p.triangles[3 * t + std::size_t(v)])];
        lo[0] = std::min(lo[0], q.x), hi[0] = std::max(hi[0], q.x);
        lo[1] = std::min(lo[1], q.y), hi[1] = std::max(hi[1], q.y);
      }
      if (!(hi[0] >= -margin && hi[1] >= -margin && lo[0] < options.width + margin &&
            lo[1] < options.height + margin))
        continue;
      const auto tileOf = [](double v, int tiles) {
        return int(std::clamp(std::floor(v / kTile), 0.0, double(tiles - 1)));
      };
      const int bx0 = tileOf(lo[0] - margin, tilesX), bx1 = tileOf(hi[0] + margin, tilesX);
      const int by0 = tileOf(lo[1] - margin, tilesY), by1 = tileOf(hi[1] + margin, tilesY);
      for (int by = by0; by <= by1; ++by)
        for (int bx = bx0; bx <= bx1; ++bx)
          bins[std::size_t(by) * std::size_t(tilesX) + std::size_t(bx)].push_back({int(i), int(t)});
    }
  }

  RasterImage out;
  out.width = options.width;
  out.height = options.height;
  out.rgba.assign(std::size_t(out.width) * std::size_t(out.height) * 4, 0);
  detail::parallelFor(bins.size(), 1, [&](std::size_t b) {
    const std::vector<TileEntry>& entries = bins[b];
    if (entries.empty()) return;
    const int tx0 = int(b % std::size_t(tilesX)) * kTile, ty0 = int(b / std::size_t(tilesX)) * kTile;
    const int tx1 = std::min(tx0 + kTile, options.width), ty1 = std::min(ty0 + kTile, options.height);
    std::vector<MediaPixel> acc(std::size_t(kTile) * kTile);
    StrokeTile tile(tx0 - margin, ty0 - margin, kTile + 2 * margin, kTile + 2 * margin);
    for (std::size_t e = 0; e < entries.size();) {
      const int s = entries[e].stroke;
      for (; e < entries.size() && entries[e].stroke == s; ++e)
        tile.draw(prepared[std::size_t(s)], entries[e].triangle);
      if (tile.empty()) continue;
      const MediaStroke& stroke = strokes[std::size_t(s)];
      MarkContext ctx;
      ctx.medium = stroke.medium;
      ctx.seed = hashOf(options.seed, std::int64_t(stroke.seed));
      ctx.length = prepared[std::size_t(s)].length;
      ctx.radius = prepared[std::size_t(s)].radius;
      ctx.scale = options.scale;
      ctx.grade = stroke.grade;
      ctx.pressure = stroke.pressure;
      ctx.paper = &paper;
      shadeStroke(tile, ctx, stroke, jitter, tx0, ty0, tx1, ty1, acc);
      tile.clear();
    }
    for (int y = ty0; y < ty1; ++y)
      for (int x = tx0; x < tx1; ++x) {
        const MediaPixel& p = acc[std::size_t(y - ty0) * kTile + std::size_t(x - tx0)];
        const std::uint8_t alpha = toByte(p.alpha);
        if (alpha == 0) continue;
        std::uint8_t* q = &out.rgba[(std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * 4];
        q[0] = toByte(p.colour.x), q[1] = toByte(p.colour.y), q[2] = toByte(p.colour.z), q[3] = alpha;
      }
  });
  return out;
}

}  // namespace photic
