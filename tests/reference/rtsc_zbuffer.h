// rtsc's hidden-line removal and line rendering as the reference README
// (tests/data/rtsc-reference/README.md) describes them: a z-buffer of every
// triangle at pixel centres with glPolygonOffset(5, 30)'s offset, line
// samples every 0.25 px, each visible sample a 2 px disc. Applied to Photic's
// lines it measures their placement apart from Photic's own visibility
// (object-space rays), which judges lines on the contour differently.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/mesh/TriMesh.h"
#include "photic/output/Drawing.h"

namespace photic::testing {

struct RtscView {
  Projector projector;
  double near, far;  // gluPerspective's planes, working-space units
  // gluPerspective's window depth in [0, 1] of a point `z` in front of the eye.
  double windowDepth(double z) const { return 0.5 * ((far + near) / (far - near) - 2 * far * near / ((far - near) * z)) + 0.5; }
  Vec3 window(Vec3 p) const {
    const Vec2 q = projector.toPixel(p);
    return {q.x, q.y, windowDepth(projector.depth(p))};
  }
};

// Between the near and far planes, at a finite pixel well inside int range
// (the z-buffer clips nothing else, as none of the reference views needs it).
inline bool inFront(Vec3 w) {
  return w.z >= 0 && w.z <= 1 && std::abs(w.x) < 1e6 && std::abs(w.y) < 1e6;
}

// Per pixel: the nearest triangle's window depth plus that triangle's offset.
inline std::vector<double> meshDepth(const TriMesh& mesh, const RtscView& view) {
  const int W = view.projector.width(), H = view.projector.height();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> nearest(std::size_t(W) * H, inf), stored(nearest.size(), inf);
  for (const auto& f : mesh.faces) {
    const Vec3 a = view.window(mesh.positions[f[0]]), b = view.window(mesh.positions[f[1]]),
               c = view.window(mesh.positions[f[2]]);
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (!(inFront(a) && inFront(b) && inFront(c)) || area == 0) continue;
    // The depth plane z = z_a + gx (x - x_a) + gy (y - y_a).
    const double gx = ((b.z - a.z) * (c.y - a.y) - (c.z - a.z) * (b.y - a.y)) / area;
    const double gy = ((c.z - a.z) * (b.x - a.x) - (b.z - a.z) * (c.x - a.x)) / area;
    const double offset = 5 * std::max(std::abs(gx), std::abs(gy)) + 30 * std::ldexp(1.0, -24);
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))),
              x1 = std::min(W - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
              y1 = std::min(H - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double wa = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) / area;
        const double wb = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) / area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;  // no back-face culling: area's sign is divided out
        const double z = wa * a.z + wb * b.z + wc * c.z;
        const std::size_t i = std::size_t(y) * W + x;
        if (z < nearest[i]) nearest[i] = z, stored[i] = z + offset;
      }
  }
  return stored;
}

// rtsc's back-face culling of ridges and valleys (its main pass draws them
// with do_bfcull): the segments of `lines` whose face turns away from the
// viewer at all three corners (n·v <= 0 per corner, rtsc's per-vertex n·v)
// are left out. A segment lies in the face of its first vertex (LineVertex::face).
inline std::vector<Polyline> cullBackFaceSegments(const std::vector<Polyline>& lines, const TriMesh& mesh,
                                                  const std::vector<Vec3>& normals, const Camera& camera) {
  std::vector<Polyline> out;
  auto away = [&](int f) {
    if (f < 0 || std::size_t(f) >= mesh.faces.size()) return false;
    for (int c : mesh.faces[f])
      if (dot(normals[c], camera.toViewer(mesh.positions[c])) > 0) return false;
    return true;
  };
  for (const Polyline& line : lines) {
    const std::size_t n = line.vertices.size(), segments = line.closed ? n : n - 1;
    Polyline piece;
    auto flush = [&] {
      if (piece.vertices.size() >= 2) out.push_back(piece);
      piece.vertices.clear();
    };
    for (std::size_t s = 0; s < segments; ++s) {
      if (away(line.vertices[s].face)) {
        flush();
        continue;
      }
      if (piece.vertices.empty()) piece.vertices.push_back(line.vertices[s]);
      piece.vertices.push_back(line.vertices[(s + 1) % n]);
    }
    flush();
  }
  return out;
}

// The visible samples of `lines` drawn as rtsc draws them, black on white
// (a pixel is dark where its centre is within 1 px of a visible sample,
// which is where a 2 px disc covers it by more than one half).
inline RasterImage drawVisible(const std::vector<Polyline>& lines, const RtscView& view,
                               const std::vector<double>& depth) {
  const int W = view.projector.width(), H = view.projector.height();
  RasterImage out{W, H, std::vector<std::uint8_t>(std::size_t(W) * H * 4, 255)};
  auto stamp = [&](double x, double y) {
    for (int py = int(std::floor(y - 1)); py <= int(std::floor(y + 1)); ++py)
      for (int px = int(std::floor(x - 1)); px <= int(std::floor(x + 1)); ++px) {
        if (px < 0 || py < 0 || px >= W || py >= H) continue;
        if (std::hypot(px + 0.5 - x, py + 0.5 - y) >= 1) continue;
        std::uint8_t* p = &out.rgba[(std::size_t(py) * W + px) * 4];
        p[0] = p[1] = p[2] = 0;
      }
  };
  for (const Polyline& line : lines) {
    const std::size_t n = line.vertices.size(), segments = line.closed ? n : n - 1;
    for (std::size_t s = 0; s < segments; ++s) {
      const Vec3 a = view.window(line.vertices[s].position), b = view.window(line.vertices[(s + 1) % n].position);
      if (!(inFront(a) && inFront(b))) continue;
      const int samples = std::max(1, int(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.25)));
      for (int k = 0; k <= samples; ++k) {
        const double u = double(k) / samples;
        const double x = a.x + u * (b.x - a.x), y = a.y + u * (b.y - a.y), z = a.z + u * (b.z - a.z);
        const int px = int(std::floor(x)), py = int(std::floor(y));
        if (px < 0 || py < 0 || px >= W || py >= H) continue;
        if (z < depth[std::size_t(py) * W + px]) stamp(x, y);
      }
    }
  }
  return out;
}

}  // namespace photic::testing
