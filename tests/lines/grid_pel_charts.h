// Geometry-image charts built by hand for the grid PEL tests (the chart is
// plain data), and the exact PELs of their surfaces to measure against.
#pragma once
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>

#include "photic/core/Camera.h"
#include "photic/geometry/geometry_image.h"
#include "photic/lines/LineSet.h"

namespace photic::testing {

// Orthographic, looking at the origin along −l, so the headlight is the
// directional light l (the only thing of the camera PELs read).
inline Camera orthoToward(Vec3 l) {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = l * 5;
  return c;
}

// A first-order dual number in two variables: value and ∂/∂x, ∂/∂y, so a
// function written once gives its exact gradient.
struct Dual {
  double v = 0, dx = 0, dy = 0;
};
inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.dx + b.dx, a.dy + b.dy}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.dx - b.dx, a.dy - b.dy}; }
inline Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.dx * b.v + a.v * b.dx, a.dy * b.v + a.v * b.dy}; }
inline Dual operator/(Dual a, Dual b) {
  return {a.v / b.v, (a.dx * b.v - a.v * b.dx) / (b.v * b.v), (a.dy * b.v - a.v * b.dy) / (b.v * b.v)};
}
inline Dual operator+(Dual a, double b) { return {a.v + b, a.dx, a.dy}; }
inline Dual operator*(double s, Dual a) { return {s * a.v, s * a.dx, s * a.dy}; }
inline Dual operator-(Dual a) { return {-a.v, -a.dx, -a.dy}; }
inline Dual exp(Dual a) {
  const double e = std::exp(a.v);
  return {e, e * a.dx, e * a.dy};
}
inline Dual sqrt(Dual a) {
  const double s = std::sqrt(a.v);
  return {s, a.dx / (2 * s), a.dy / (2 * s)};
}

// The Gaussian bump z = H(x, y) = A exp(−(x² + y²)/s) and its exact PEL
// fields under a directional light l (f = n·l), computed intrinsically in
// the height field's coordinates: metric G = I + ∇H∇Hᵀ, ∇f = G⁻¹ df,
// g = sqrt(df G⁻¹ dfᵀ), h = dg G⁻¹ dfᵀ / g (dg exact by duals).
struct GaussianBump {
  double A = 0.3, s = 0.18;

  double height(double x, double y) const { return A * std::exp(-(x * x + y * y) / s); }
  Vec3 normal(double x, double y) const {
    const double e = height(x, y);
    return normalized({2 * x / s * e, 2 * y / s * e, 1});
  }
  // H'(r) of the profile and the conformal (isothermal) coordinates of the
  // surface of revolution: plane radius R(r) = r exp(I(r)),
  // I(r) = ∫_0^r (sqrt(1 + H'(ρ)²) − 1)/ρ dρ, whose integrand is q(r).
  double slope(double r) const { return -2 * r / s * A * std::exp(-r * r / s); }
  double q(double r) const {
    const double d = slope(r);
    return 4 * r * A * A * std::exp(-2 * r * r / s) / (s * s) / (std::sqrt(1 + d * d) + 1);
  }

  template <class T>
  T g(T x, T y, Vec3 l, T* fx = nullptr, T* fy = nullptr, T* gi = nullptr) const {
    using std::exp, std::sqrt;
    const T e = A * exp(-1.0 / s * (x * x + y * y));
    const T Hx = -2.0 / s * x * e, Hy = -2.0 / s * y * e;
    const T Hxx = (4.0 / (s * s) * x * x + (-2.0 / s)) * e, Hxy = 4.0 / (s * s) * x * y * e;
    const T Hyy = (4.0 / (s * s) * y * y + (-2.0 / s)) * e;
    const T W2 = Hx * Hx + Hy * Hy + 1.0, W = sqrt(W2);
    const T ml = -l.x * Hx - l.y * Hy + l.z;
    const T Wx = (Hx * Hxx + Hy * Hxy) / W, Wy = (Hx * Hxy + Hy * Hyy) / W;
    const T Fx = (-l.x * Hxx - l.y * Hxy) / W - ml * Wx / W2;
    const T Fy = (-l.x * Hxy - l.y * Hyy) / W - ml * Wy / W2;
    const T i11 = (Hy * Hy + 1.0) / W2, i12 = -(Hx * Hy) / W2, i22 = (Hx * Hx + 1.0) / W2;
    if (fx) {
      *fx = Fx;
      *fy = Fy;
      gi[0] = i11;
      gi[1] = i12;
      gi[2] = i22;
    }
    return sqrt(Fx * Fx * i11 + 2.0 * Fx * Fy * i12 + Fy * Fy * i22);
  }
  // h = D_w|∇f| at (x, y); `w` gets the coordinate vector of w (G⁻¹df/g).
  double h(double x, double y, Vec3 l, Vec2* w = nullptr) const {
    Dual fx, fy, gi[3];
    const Dual gd = g(Dual{x, 1, 0}, Dual{y, 0, 1}, l, &fx, &fy, gi);
    const double wx = (gi[0].v * fx.v + gi[1].v * fy.v) / gd.v, wy = (gi[1].v * fx.v + gi[2].v * fy.v) / gd.v;
    if (w) *w = {wx, wy};
    return gd.dx * wx + gd.dy * wy;
  }
  // D_w h by a central difference along w (only its sign is read).
  double k(double x, double y, Vec3 l) const {
    Vec2 w;
    h(x, y, l, &w);
    const double e = 1e-5;
    return (h(x + e * w.x, y + e * w.y, l) - h(x - e * w.x, y - e * w.y, l)) / (2 * e);
  }
};

// The face of a testing::heightField mesh (nx × ny squares over
// [x0, x1] × [y0, y1], alternating diagonals) under (x, y), and its barycentric.
inline int heightFieldFace(int nx, int ny, double x0, double x1, double y0, double y1, double x, double y,
                           Vec3& bary) {
  const double u = (x - x0) / (x1 - x0) * nx, v = (y - y0) / (y1 - y0) * ny;
  const int i = std::clamp(int(std::floor(u)), 0, nx - 1), j = std::clamp(int(std::floor(v)), 0, ny - 1);
  const double a = u - i, b = v - j;
  const int cell = 2 * (j * nx + i);
  // Even cells: faces (p00, p10, p11) below the diagonal, (p00, p11, p01)
  // above; odd cells: (p00, p10, p01), then (p10, p11, p01).
  const bool even = (i + j) % 2 == 0, first = even ? b <= a : a + b <= 1;
  if (even)
    bary = first ? Vec3{1 - a, a - b, b} : Vec3{1 - b, a, b - a};
  else
    bary = first ? Vec3{1 - a - b, a, b} : Vec3{1 - b, a + b - 1, 1 - a};
  return first ? cell : cell + 1;
}

// An empty chart of width × height texels, every texel invalid.
inline GeometryImageChart emptyChart(int width, int height) {
  GeometryImageChart c;
  c.width = width;
  c.height = height;
  const std::size_t n = std::size_t(width) * height;
  c.position.assign(n, {0, 0, 0});
  c.normal.assign(n, {0, 0, 1});
  c.scale.assign(n, 0.f);
  c.face.assign(n, -1);
  c.barycentric.assign(n, {1, 0, 0});
  c.own.assign(n, 1);
  return c;
}

// The bump resampled through its exact conformal map onto N × N texels over
// the plane square [−1, 1]²: texel centre (u, v) → radius R, surface radius
// r(R) by Newton on ln r + I(r) = ln R, point λ(u, v, H) with λ = r/R =
// exp(−I(r)) (the stretch, equal in every direction), σ = λ · 2/N. Faces
// from a heightField(nx, nx) mesh over [−1, 1]².
GeometryImageChart conformalBumpChart(const GaussianBump& bump, int N, int meshN);

// The bump through its own, non-conformal map (x, y) → (x, y, H): N × N
// texels over [−1, 1]², σ = sqrt(dA_3D/dA_2D) = 2/N · sqrt(1 + |∇H|²) as
// the interface defines it for any map.
GeometryImageChart heightFieldBumpChart(const GaussianBump& bump, int N, int meshN);

// A spherical cap (unit sphere, within 60° of +z) resampled on N × N texels
// over the square [lo, lo + side]² of a plane z, through a conformal map
// z → w (dw/dz of modulus `stretch`) and the inverse stereographic
// projection from −z; σ = side/N · |dw/dz| · 2/(1 + |w|²). With
// `compensate` false, σ = 1 (the scale ignored). Every texel has face 0.
struct PlaneMap {
  std::function<std::complex<double>(std::complex<double>)> w;
  std::function<double(std::complex<double>)> stretch;
  Vec2 lo;
  double side = 0;
};
GeometryImageChart sphereCapChart(const PlaneMap& map, int N, bool compensate = true);

// The distance from p to the nearest segment (or vertex) of `lines`.
double distanceToLines(Vec3 p, const std::vector<Polyline>& lines);

}  // namespace photic::testing
