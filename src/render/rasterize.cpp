// Software z-buffer rasteriser for the shaded underlay. Vertices go through
// Projector, the same mapping the line drawing uses, so both register; pixel
// (x, y) covers [x, x+1) × [y, y+1) as in cairo. The image is cut into bands
// of rows rendered in parallel; every sample's value depends only on the
// triangles (visited in a fixed order), never on the band or thread, so the
// result is identical for any thread count.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/render/shading.h"

namespace photic {

namespace {
constexpr int kMaxSide = 16384;
// The near plane of projectPolylines (output/project.cpp): surface behind it
// is cut away exactly where the lines are cut.
constexpr double kNearDepth = 1e-3;
constexpr int kBandRows = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every vertex the triangles use: the mesh's, then the ones near-plane
// clipping creates.
struct Vertices {
  std::vector<Vec2> pixel;
  std::vector<double> depth;
  std::vector<double> weight;  // 1/depth under perspective (perspective-correct interpolation), else 1
  std::vector<Vec3> position, normal;
};

struct ScreenTriangle {
  std::array<int, 3> v;
  int face;
  bool flip;     // back-facing and two-sided: normals turned toward the viewer
  double area2;  // |twice the signed pixel area|
  double sign;   // orientation of v in pixel space (+1 or -1)
  int x0, x1, y0, y1;  // covered pixel range, inclusive, clamped to the image
};

double edge(Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

void validate(const Camera& camera, int width, int height, const ShadingParameters& p) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw ParameterError("shaded image size " + std::to_string(width) + "x" + std::to_string(height) +
                         ": width and height must be in 1.." + std::to_string(kMaxSide));
  if (p.samplesPerAxis < 1 || p.samplesPerAxis > 4)
    throw ParameterError("shading samples per axis " + std::to_string(p.samplesPerAxis) + ": must be in 1..4");
  if (p.toonBands < 1 || p.toonBands > 256)
    throw ParameterError("toon bands " + std::to_string(p.toonBands) + ": must be in 1..256");
  for (const Vec3 c : {p.baseColor, p.goochBlue, p.goochYellow, p.skyColor, p.groundColor, p.lightDirection,
                       p.hemisphereUp})
    if (!isFinite(c)) throw ParameterError("shading parameters: colours and directions must be finite");
  if (!std::isfinite(p.ambient) || p.ambient < 0 || p.ambient > 1)
    throw ParameterError("shading ambient must be in [0, 1]");
  if (!std::isfinite(p.goochAlpha) || !std::isfinite(p.goochBeta))
    throw ParameterError("Gooch alpha and beta must be finite");
  if (!isFinite(camera.eye) || !isFinite(camera.target) || !isFinite(camera.up) ||
      squaredNorm(camera.target - camera.eye) == 0)
    throw ParameterError("camera: eye and target must be finite and distinct");
  if (camera.isPerspective() && !(camera.fovYDegrees > 0 && camera.fovYDegrees < 180))
    throw ParameterError("camera: the field of view must be in (0, 180) degrees");
  if (!camera.isPerspective() && !(camera.orthoHeight > 0 && std::isfinite(camera.orthoHeight)))
    throw ParameterError("camera: the orthographic height must be > 0");
}

class TriangleSetup {
 public:
  TriangleSetup(const Geometry& g, const Camera& camera, const Projector& projector, bool twoSided)
      : projector_(projector), perspective_(camera.isPerspective()), twoSided_(twoSided) {
    const auto& positions = g.mesh().positions;
    const auto& normals = g.vertexNormals();
    const std::size_t n = positions.size();
    vertices_.pixel.resize(n);
    vertices_.depth.resize(n);
    vertices_.weight.resize(n);
    vertices_.position = positions;
    vertices_.normal = normals;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) project(i);
    });
    for (std::size_t f = 0; f < g.faceCount(); ++f) addFace(static_cast<int>(f), g.mesh().faces[f]);
  }

  const Vertices& vertices() const { return vertices_; }
  const std::vector<ScreenTriangle>& triangles() const { return triangles_; }

 private:
  void project(std::size_t i) {
    const double d = projector_.depth(vertices_.position[i]);
    vertices_.depth[i] = d;
    vertices_.weight[i] = perspective_ ? 1.0 / d : 1.0;
    vertices_.pixel[i] = projector_.toPixel(vertices_.position[i]);
  }

  int addVertex(Vec3 position, Vec3 normal) {
    vertices_.position.push_back(position);
    vertices_.normal.push_back(normal);
    vertices_.pixel.emplace_back();
    vertices_.depth.push_back(0);
    vertices_.weight.push_back(0);
    project(vertices_.position.size() - 1);
    return static_cast<int>(vertices_.position.size()) - 1;
  }

  bool inFront(int v) const { return !perspective_ || vertices_.depth[v] >= kNearDepth; }

  void addFace(int face, const std::array<int, 3>& corners) {
    const int front = inFront(corners[0]) + inFront(corners[1]) + inFront(corners[2]);
    if (front == 3) return addTriangle(face, corners);
    if (front == 0) return;
    // Sutherland–Hodgman against the near plane; attributes are linear in
    // world space along an edge, so the new corners get lerped normals.
    std::vector<int> polygon;
    for (int k = 0; k < 3; ++k) {
      const int a = corners[k], b = corners[(k + 1) % 3];
      if (inFront(a)) polygon.push_back(a);
      if (inFront(a) != inFront(b)) {
        const double t = (kNearDepth - vertices_.depth[a]) / (vertices_.depth[b] - vertices_.depth[a]);
        const Vec3 p = vertices_.position[a] + (vertices_.position[b] - vertices_.position[a]) * t;
        const Vec3 nrm = vertices_.normal[a] + (vertices_.normal[b] - vertices_.normal[a]) * t;
        polygon.push_back(addVertex(p, nrm));
      }
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) addTriangle(face, {polygon[0], polygon[k], polygon[k + 1]});
  }

  void addTriangle(int face, const std::array<int, 3>& v) {
    const Vec2 a = vertices_.pixel[v[0]], b = vertices_.pixel[v[1]], c = vertices_.pixel[v[2]];
    const double area = edge(a, b, c);
    // Edge-on triangles cover no sample; non-finite ones cannot be placed.
    if (!(std::abs(area) > 0) || !std::isfinite(area)) return;
    const double minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const double minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    const int w = projector_.width(), h = projector_.height();
    // A triangle starting at the far border or ending before the near one covers no sample centre.
    if (maxX < 0 || maxY < 0 || minX >= w || minY >= h) return;
    ScreenTriangle t;
    t.v = v;
    t.face = face;
    // Faces counter-clockwise from outside turn clockwise in pixel space (y
    // points down), where this signed area is negative.
    t.flip = twoSided_ && area > 0;
    t.area2 = std::abs(area);
    t.sign = area > 0 ? 1.0 : -1.0;
    // Clamped as doubles first: near the near plane coordinates exceed int.
    t.x0 = static_cast<int>(std::floor(std::max(0.0, minX)));
    t.x1 = static_cast<int>(std::floor(std::min(w - 1.0, maxX)));
    t.y0 = static_cast<int>(std::floor(std::max(0.0, minY)));
    t.y1 = static_cast<int>(std::floor(std::min(h - 1.0, maxY)));
    triangles_.push_back(t);
  }

  const Projector& projector_;
  bool perspective_, twoSided_;
  Vertices vertices_;
  std::vector<ScreenTriangle> triangles_;
};

// What a sample keeps of its nearest triangle: enough to interpolate later,
// so only visible samples are shaded.
struct SampleBuffer {
  std::vector<double> depth;
  std::vector<int> triangle;
  std::vector<float> l1, l2;  // perspective-correct barycentrics of corners 1 and 2
  void reset(std::size_t n) {
    depth.assign(n, kInf);
    triangle.assign(n, -1);
    l1.assign(n, 0);
    l2.assign(n, 0);
  }
};

// Edge ownership for samples exactly on an edge (top-left rule): of the two
// triangles sharing an edge, which walk it in opposite directions once both
// are taken counter-clockwise, exactly one owns it — no gaps, no double hits.
bool ownsEdge(Vec2 a, Vec2 b, double sign) {
  const double dx = (b.x - a.x) * sign, dy = (b.y - a.y) * sign;
  return dy < 0 || (dy == 0 && dx > 0);
}

class BandRenderer {
 public:
  BandRenderer(const TriangleSetup& setup, const Camera& camera, int width, int height,
               const ShadingParameters& p)
      : v_(setup.vertices()), tris_(setup.triangles()), camera_(camera), width_(width), height_(height), p_(p),
        s_(p.samplesPerAxis) {
    forward_ = camera.forward();
    up_ = squaredNorm(p.hemisphereUp) > 0 ? normalized(p.hemisphereUp) : camera.trueUp();
    directional_ = squaredNorm(p.lightDirection) > 0 || p.light == MainLight::Headlight ||
                   !camera.isPerspective();
    light_ = squaredNorm(p.lightDirection) > 0 ? normalized(p.lightDirection) : -forward_;
  }

  void render(int y0, int y1, const std::vector<int>& list, ShadedRender& out) const {
    const int sw = width_ * s_, rows = (y1 - y0) * s_;
    SampleBuffer buffer;
    buffer.reset(static_cast<std::size_t>(sw) * rows);
    for (const int t : list) rasterize(tris_[t], t, y0, y1, buffer);
    resolve(y0, y1, buffer, out);
  }

 private:
  void rasterize(const ScreenTriangle& t, int index, int y0, int y1, SampleBuffer& buf) const {
    const Vec2 a = v_.pixel[t.v[0]], b = v_.pixel[t.v[1]], c = v_.pixel[t.v[2]];
    const bool own0 = ownsEdge(b, c, t.sign), own1 = ownsEdge(c, a, t.sign), own2 = ownsEdge(a, b, t.sign);
    const double q0 = v_.weight[t.v[0]], q1 = v_.weight[t.v[1]], q2 = v_.weight[t.v[2]];
    const double d0 = v_.depth[t.v[0]], d1 = v_.depth[t.v[1]], d2 = v_.depth[t.v[2]];
    const int sw = width_ * s_;
    const int row0 = std::max(t.y0, y0) * s_, row1 = (std::min(t.y1, y1 - 1) + 1) * s_;
    for (int sy = row0; sy < row1; ++sy) {
      const double y = (sy + 0.5) / s_;
      for (int sx = t.x0 * s_; sx < (t.x1 + 1) * s_; ++sx) {
        const Vec2 sample{(sx + 0.5) / s_, y};
        const double w0 = edge(b, c, sample) * t.sign, w1 = edge(c, a, sample) * t.sign,
                     w2 = edge(a, b, sample) * t.sign;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        if ((w0 == 0 && !own0) || (w1 == 0 && !own1) || (w2 == 0 && !own2)) continue;
        // Screen-space barycentrics weighted by 1/depth are the surface's own
        // barycentrics under perspective (constant weights: orthographic).
        const double u0 = w0 * q0, u1 = w1 * q1, u2 = w2 * q2, sum = u0 + u1 + u2;
        if (!(sum > 0)) continue;
        const double l1 = u1 / sum, l2 = u2 / sum;
        const double depth = (1 - l1 - l2) * d0 + l1 * d1 + l2 * d2;
        const std::size_t i = static_cast<std::size_t>(sy - y0 * s_) * sw + sx;
        // Strict: at equal depth the earlier triangle stays, whatever the threads.
        if (!(depth < buf.depth[i])) continue;
        buf.depth[i] = depth;
        buf.triangle[i] = index;
        buf.l1[i] = static_cast<float>(l1);
        buf.l2[i] = static_cast<float>(l2);
      }
    }
  }

  Vec3 sampleColor(const ScreenTriangle& t, double l1, double l2) const {
    const double l0 = 1 - l1 - l2;
    Vec3 n = normalized(v_.normal[t.v[0]] * l0 + v_.normal[t.v[1]] * l1 + v_.normal[t.v[2]] * l2);
    if (squaredNorm(n) == 0) {
      // Opposite vertex normals cancel (a degenerate spot): the face's plane decides.
      const Vec3 p0 = v_.position[t.v[0]], p1 = v_.position[t.v[1]], p2 = v_.position[t.v[2]];
      n = normalized(cross(p1 - p0, p2 - p0));
    }
    if (t.flip) n = -n;
    Vec3 l = light_;
    if (!directional_) {
      const Vec3 p = v_.position[t.v[0]] * l0 + v_.position[t.v[1]] * l1 + v_.position[t.v[2]] * l2;
      l = camera_.toViewer(p);
    }
    const Vec3 c = shadeColor(p_, n, l, up_);
    return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
  }

  void resolve(int y0, int y1, const SampleBuffer& buf, ShadedRender& out) const {
    const int sw = width_ * s_, perPixel = s_ * s_;
    const bool white = p_.background == Background::White;
    const auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width_; ++x) {
        Vec3 sum{0, 0, 0};
        int covered = 0;
        double nearest = kInf;
        for (int j = 0; j < s_; ++j)
          for (int i = 0; i < s_; ++i) {
            const std::size_t k = static_cast<std::size_t>((y - y0) * s_ + j) * sw + x * s_ + i;
            const int t = buf.triangle[k];
            if (t < 0) continue;
            sum += sampleColor(tris_[t], buf.l1[k], buf.l2[k]);
            ++covered;
            nearest = std::min(nearest, buf.depth[k]);
          }
        const std::size_t pixel = static_cast<std::size_t>(y) * width_ + x;
        std::uint8_t* rgba = out.image.rgba.data() + 4 * pixel;
        const double alpha = static_cast<double>(covered) / perPixel;
        // Straight alpha: a partly covered pixel keeps the mean colour of its
        // covered samples; on white the missing samples count as white.
        const Vec3 color = white ? (sum + Vec3{1, 1, 1} * (perPixel - covered)) / perPixel
                                 : (covered > 0 ? sum / covered : Vec3{0, 0, 0});
        rgba[0] = byte(color.x);
        rgba[1] = byte(color.y);
        rgba[2] = byte(color.z);
        rgba[3] = white ? 255 : byte(alpha);
        out.coverage[pixel] = byte(alpha);
        out.depth[pixel] = static_cast<float>(nearest);
      }
  }

  const Vertices& v_;
  const std::vector<ScreenTriangle>& tris_;
  const Camera& camera_;
  int width_, height_;
  const ShadingParameters& p_;
  int s_;
  Vec3 forward_, up_, light_;
  bool directional_;
};
}  // namespace

ShadedRender renderShadedBuffers(const Geometry& geometry, const Camera& camera, int width, int height,
                                 const ShadingParameters& parameters) {
  validate(camera, width, height, parameters);
  const Projector projector(camera, width, height);
  const TriangleSetup setup(geometry, camera, projector, parameters.twoSided);

  // Each band lists its triangles in increasing index order: the z-test's
  // tie-break order, the same in every band.
  const int bands = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(bands));
  const auto& tris = setup.triangles();
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int b = tris[t].y0 / kBandRows; b <= tris[t].y1 / kBandRows; ++b) lists[b].push_back(static_cast<int>(t));

  ShadedRender out;
  out.image.width = width;
  out.image.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  out.image.rgba.assign(pixels * 4, 0);
  out.depth.assign(pixels, std::numeric_limits<float>::infinity());
  out.coverage.assign(pixels, 0);

  const BandRenderer renderer(setup, camera, width, height, parameters);
  tbb::parallel_for(tbb::blocked_range<int>(0, bands, 1), [&](const tbb::blocked_range<int>& r) {
    for (int b = r.begin(); b != r.end(); ++b)
      renderer.render(b * kBandRows, std::min(height, (b + 1) * kBandRows), lists[b], out);
  });
  return out;
}

RasterImage renderShaded(const Geometry& geometry, const Camera& camera, int width, int height,
                         const ShadingParameters& parameters) {
  return renderShadedBuffers(geometry, camera, width, height, parameters).image;
}

}  // namespace photic
