// PELs on geometry images (SPEC 1.6; lines/pel_geometry_image.h,
// docs/geometry-images-pel.md).
#include "photic/lines/pel_geometry_image.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "../core/parallel.h"
#include "grid_zero_set.h"
#include "seam_join.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"
#include "photic/lines/trace.h"

namespace photic {
namespace {

// One illumination function's chain on one chart. The has* arrays say where
// each quantity is defined; they are separate so that a pass writes one while
// its stencils read the previous one from other threads' rows.
struct GridFunction {
  std::vector<double> f, g, h, k, wx, wy;
  std::vector<std::uint8_t> hasF, hasG, hasW, hasH, hasK;

  void resize(std::size_t n) {
    for (auto* v : {&f, &g, &h, &k, &wx, &wy}) v->assign(n, 0.0);
    for (auto* v : {&hasF, &hasG, &hasW, &hasH, &hasK}) v->assign(n, 0);
  }
};

// The Chebyshev distance (texels) from a texel to the farthest f its
// marching-squares cells read: test reads h one texel away, h reads g, g
// reads f, and a cell's corners are one texel from each other.
constexpr int kStencilReach = 4;

std::size_t texelCount(const GeometryImageChart& c) { return std::size_t(c.width) * std::size_t(c.height); }

// body(x, y, t) for every texel, rows in parallel (each texel written by one iteration).
template <class F>
void forTexels(const GeometryImageChart& c, F&& body) {
  detail::parallelFor(std::size_t(c.height), 8, [&](std::size_t y) {
    for (int x = 0; x < c.width; ++x) body(x, int(y), y * std::size_t(c.width) + x);
  });
}

// ∂q along one grid axis (dx, dy) at texel (x, y), in texel units: central
// where both neighbours hold q; else one-sided, of second order where two
// texels on that side hold q (a first-order difference at a chart's border
// would put an O(1) error into the next derivative of the chain, and
// spurious zeros of h along the border), of first order where only one
// does; false where no neighbour holds q.
bool axisDerivative(const GeometryImageChart& c, const std::vector<double>& q, const std::vector<std::uint8_t>& has,
                    int x, int y, int dx, int dy, double& out) {
  auto holds = [&](int i) {
    const int xx = x + i * dx, yy = y + i * dy;
    return xx >= 0 && yy >= 0 && xx < c.width && yy < c.height && has[std::size_t(yy) * c.width + xx];
  };
  const std::ptrdiff_t t = std::ptrdiff_t(y) * c.width + x, step = std::ptrdiff_t(dy) * c.width + dx;
  auto at = [&](int i) { return q[t + i * step]; };
  if (holds(-1) && holds(1)) {
    out = 0.5 * (at(1) - at(-1));
    return true;
  }
  for (int side : {1, -1}) {
    if (!holds(side)) continue;
    out = holds(2 * side) ? side * (-1.5 * at(0) + 2 * at(side) - 0.5 * at(2 * side)) : side * (at(side) - at(0));
    return true;
  }
  return false;
}

bool gridGradient(const GeometryImageChart& c, const std::vector<double>& q, const std::vector<std::uint8_t>& has, int x,
                  int y, double& gx, double& gy) {
  return axisDerivative(c, q, has, x, y, 1, 0, gx) && axisDerivative(c, q, has, x, y, 0, 1, gy);
}

// g, w, h, test from F.f where F.hasF. A conformal map's 3D gradient is the
// grid gradient rotated and divided by σ, so |∇f| = |∇_uv f|/σ and
// D_w x = ∇_uv x · ŵ_uv / σ (the rotation keeps dot products).
void differentiate(const GeometryImageChart& c, GridFunction& F, double minGradient) {
  forTexels(c, [&](int x, int y, std::size_t t) {
    double fx, fy;
    if (!F.hasF[t] || !gridGradient(c, F.f, F.hasF, x, y, fx, fy)) return;
    // Not std::hypot: gradients of f = n·l cannot overflow, and libm's hypot
    // took a tenth of the frame.
    const double uv = std::sqrt(fx * fx + fy * fy);
    F.g[t] = uv / c.scale[t];
    F.hasG[t] = 1;
    if (F.g[t] > minGradient) {
      F.wx[t] = fx / uv;
      F.wy[t] = fy / uv;
      F.hasW[t] = 1;
    }
  });
  // D_w of `in` into `out` where w is defined and `in`'s stencil holds.
  auto directional = [&](const std::vector<double>& in, const std::vector<std::uint8_t>& hasIn,
                         std::vector<double>& out, std::vector<std::uint8_t>& hasOut) {
    forTexels(c, [&](int x, int y, std::size_t t) {
      double ix, iy;
      if (!F.hasW[t] || !hasIn[t] || !gridGradient(c, in, hasIn, x, y, ix, iy)) return;
      out[t] = (ix * F.wx[t] + iy * F.wy[t]) / c.scale[t];
      hasOut[t] = 1;
    });
  };
  directional(F.g, F.hasG, F.h, F.hasH);
  directional(F.h, F.hasH, F.k, F.hasK);
}

bool usable(const GeometryImageChart& c, std::size_t t) {
  return c.face[t] >= 0 && std::isfinite(c.scale[t]) && c.scale[t] > 0;
}

// Per texel the label of its face's corner with the largest barycentric weight.
std::vector<int> texelRegions(const GeometryImageChart& c, const Geometry& geometry, const PreparedLights& lights) {
  std::vector<int> region(texelCount(c), -1);
  if (lights.rig.auxiliary.empty() || lights.vertexRegion.empty()) return region;
  const auto& faces = geometry.mesh().faces;
  for (std::size_t t = 0; t < region.size(); ++t) {
    if (c.face[t] < 0) continue;
    const Vec3 b = c.barycentric[t];
    const int corner = b.x >= b.y && b.x >= b.z ? 0 : (b.y >= b.z ? 1 : 2);
    region[t] = lights.vertexRegion[faces[c.face[t]][corner]];
  }
  return region;
}

// `mask` grown by `radius` texels in Chebyshev distance (a square), separably.
std::vector<std::uint8_t> dilate(const GeometryImageChart& c, const std::vector<std::uint8_t>& mask, int radius) {
  std::vector<std::uint8_t> rows(mask.size(), 0), out(mask.size(), 0);
  const int W = c.width, H = c.height;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (mask[std::size_t(y) * W + x])
        for (int xx = std::max(0, x - radius); xx <= std::min(W - 1, x + radius); ++xx) rows[std::size_t(y) * W + xx] = 1;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (rows[std::size_t(y) * W + x])
        for (int yy = std::max(0, y - radius); yy <= std::min(H - 1, y + radius); ++yy) out[std::size_t(yy) * W + x] = 1;
  return out;
}

// [0]: the main light on every usable texel; [1 + L]: auxiliary light L on
// its region's texels grown by kStencilReach (empty where the chart has no
// texel of L), so every value a cell of L's region reads is L's alone.
std::vector<GridFunction> chartFunctions(const GeometryImageChart& c, const PreparedLights& lights,
                                         const Camera& camera, double minGradient, const std::vector<int>& region) {
  const std::size_t n = texelCount(c);
  std::vector<GridFunction> F(1 + lights.rig.auxiliary.size());
  F[0].resize(n);
  mainIllumination(camera, lights.rig.main, lights.rig.mainIntensity, c.position, c.normal, F[0].f);
  for (std::size_t t = 0; t < n; ++t) F[0].hasF[t] = usable(c, t);
  differentiate(c, F[0], minGradient);
  for (std::size_t L = 0; L < lights.rig.auxiliary.size(); ++L) {
    std::vector<std::uint8_t> labelled(n, 0);
    bool any = false;
    for (std::size_t t = 0; t < n; ++t)
      if (region[t] == int(L)) {
        labelled[t] = 1;
        any = true;
      }
    if (!any) continue;
    const auto domain = dilate(c, labelled, kStencilReach);
    GridFunction& G = F[1 + L];
    G.resize(n);
    const AuxiliaryLight& light = lights.rig.auxiliary[L];
    forTexels(c, [&](int, int, std::size_t t) {
      if (!domain[t] || !usable(c, t)) return;
      G.f[t] = auxiliaryIllumination(light, c.position[t], c.normal[t]);
      G.hasF[t] = 1;
    });
    differentiate(c, G, minGradient);
  }
  return F;
}

// The zero set of h on one chart, chained, as polylines on the surface.
std::vector<Polyline> chartLines(const GeometryImageChart& c, const Geometry& geometry, const PreparedLights& lights,
                                 const Camera& camera, double minGradient) {
  std::vector<Polyline> lines;
  if (c.width < 2 || c.height < 2) return lines;
  const std::vector<int> region = texelRegions(c, geometry, lights);
  const std::vector<GridFunction> F = chartFunctions(c, lights, camera, minGradient, region);
  // The function of a texel set: the highest label among them (edgeRegion's
  // priority), so the two cells of an edge read the same crossing.
  auto function = [&](std::initializer_list<std::size_t> texels) -> const GridFunction& {
    int label = -1;
    for (std::size_t t : texels) label = std::max(label, region[t]);
    return F[1 + label];
  };

  detail::GridZeroSet zs;
  zs.reset(c.width, c.height);
  const detail::GridEdges& E = zs.edges;
  std::vector<std::uint8_t> edgeValid(E.count(), 0);
  detail::parallelFor(std::size_t(E.count()), 4096, [&](std::size_t e) {
    const auto [a, b] = E.ends(int(e));
    const GridFunction& G = function({std::size_t(a), std::size_t(b)});
    if (!G.hasK[a] || !G.hasK[b]) return;
    edgeValid[e] = 1;
    const float t = zeroCrossing(G.h[a], G.h[b]);
    zs.t[e] = t;
    // A maximum of g along w (SPEC 1.1), on the chart's own side: the nearer
    // texel decides, as it gives the vertex its face.
    const int nearer = t <= 0.5f ? a : b;
    zs.kept[e] = t >= 0 && (1 - t) * G.k[a] + t * G.k[b] < 0 && c.own[nearer];
  });
  const int W = c.width;
  detail::parallelFor(zs.cell.size(), 4096, [&](std::size_t i) {
    const int x = int(i % (W - 1)), y = int(i / (W - 1));
    const std::size_t c0 = std::size_t(y) * W + x, c1 = c0 + 1, c2 = c1 + W, c3 = c0 + W;
    if (!edgeValid[E.horizontal(x, y)] || !edgeValid[E.vertical(x + 1, y)] || !edgeValid[E.horizontal(x, y + 1)] ||
        !edgeValid[E.vertical(x, y)])
      return;
    const GridFunction& G = function({c0, c1, c2, c3});
    if (!G.hasK[c0] || !G.hasK[c1] || !G.hasK[c2] || !G.hasK[c3]) return;
    zs.cell[i] = detail::cellCode(G.h[c0], G.h[c1], G.h[c2], G.h[c3]);
  });

  for (const detail::GridChain& chain : detail::traceGridZeroSet(zs)) {
    Polyline line;
    line.closed = chain.closed;
    line.vertices.reserve(chain.edges.size());
    for (int e : chain.edges) {
      const auto [a, b] = E.ends(e);
      const double t = zs.t[e];
      const GridFunction& G = function({std::size_t(a), std::size_t(b)});
      LineVertex v;
      v.position = c.position[a] * (1 - t) + c.position[b] * t;
      v.normal = normalized(c.normal[a] * (1 - t) + c.normal[b] * t);
      v.gradientMagnitude = (1 - t) * G.g[a] + t * G.g[b];
      v.face = c.face[t <= 0.5 ? a : b];
      line.vertices.push_back(v);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

GridPelFields gridPelFields(const GeometryImageChart& chart, const Geometry& geometry, const PreparedLights& lights,
                            const Camera& camera, double minGradient) {
  GridPelFields out;
  out.region = texelRegions(chart, geometry, lights);
  const std::vector<GridFunction> F = chartFunctions(chart, lights, camera, minGradient, out.region);
  const std::size_t n = texelCount(chart);
  out.f.assign(n, 0.0);
  out.g.assign(n, 0.0);
  out.h.assign(n, 0.0);
  out.test.assign(n, 0.0);
  out.valid.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const GridFunction& G = F[1 + out.region[t]];
    out.f[t] = G.f[t];
    out.g[t] = G.g[t];
    out.h[t] = G.h[t];
    out.test[t] = G.k[t];
    out.valid[t] = G.hasK[t];
  }
  return out;
}

LineSet photicExtremumLinesOnGeometryImage(const Geometry& geometry, const GeometryImage& image,
                                           const PreparedLights& lights, const Camera& camera,
                                           const PelParameters& params) {
  std::vector<std::vector<Polyline>> perChart(image.charts.size());
  detail::parallelFor(image.charts.size(), 1, [&](std::size_t i) {
    perChart[i] = chartLines(image.charts[i], geometry, lights, camera, params.minGradient);
  });
  LineSet out;
  out.type = LineType::Pel;
  std::vector<int> chartOf;
  for (std::size_t c = 0; c < perChart.size(); ++c)
    for (auto& l : perChart[c]) {
      out.lines.push_back(std::move(l));
      chartOf.push_back(int(c));
    }
  // Pieces of one line in two charts stop short of their seam on either
  // side, by 1 to 4 texels together (measured on the bunny: median 2.5,
  // three in four within 4; docs/geometry-images.md): four texels reach
  // across.
  detail::joinAtSeams(out.lines, chartOf, 4.0 * image.texelSize);
  computeStrengths(out.lines);
  out.candidates = out.lines.size();
  out.threshold = applyThreshold(out.lines, params.threshold);
  return out;
}

}  // namespace photic
