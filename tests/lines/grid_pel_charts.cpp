// Hand-built geometry-image charts for the grid PEL tests (grid_pel_charts.h).
#include "grid_pel_charts.h"

#include <limits>

namespace photic::testing {

namespace {
// I(r) of the bump's isothermal coordinates tabulated on a fine grid of r
// (5-point Gauss–Legendre per step, exact to rounding for this smooth
// integrand) and read by cubic Hermite interpolation with its exact
// derivative q(r), so the map is exact far below any texel.
struct IsothermalTable {
  const GaussianBump& bump;
  double step;
  std::vector<double> I;

  IsothermalTable(const GaussianBump& b, double rMax, int n) : bump(b), step(rMax / n), I(n + 2, 0.0) {
    static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                0.9061798459386640};
    static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                0.2369268850561891};
    for (int i = 0; i + 1 < int(I.size()); ++i) {
      double s = 0;
      for (int k = 0; k < 5; ++k) s += w[k] * bump.q((i + 0.5 + 0.5 * x[k]) * step);
      I[i + 1] = I[i] + 0.5 * step * s;
    }
  }
  double operator()(double r) const {
    const int i = std::min(int(r / step), int(I.size()) - 2);
    const double t = r / step - i, r0 = i * step, r1 = r0 + step;
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t),
                 h11 = t * t * (t - 1);
    return h00 * I[i] + h10 * step * bump.q(r0) + h01 * I[i + 1] + h11 * step * bump.q(r1);
  }
};
}  // namespace

GeometryImageChart conformalBumpChart(const GaussianBump& bump, int N, int meshN) {
  const IsothermalTable I(bump, 1.5, 6000);
  GeometryImageChart c = emptyChart(N, N);
  const double tau = 2.0 / N;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const std::size_t t = std::size_t(y) * N + x;
      const double u = -1 + (x + 0.5) * tau, v = -1 + (y + 0.5) * tau, R = std::hypot(u, v);
      double r = R;  // R ≥ r, and close: Newton from r = R converges in a few steps
      for (int it = 0; it < 30 && R > 0; ++it) {
        const double F = std::log(r) + I(r) - std::log(R), dF = 1 / r + bump.q(r);
        const double next = r - F / dF;
        if (std::abs(next - r) < 1e-15) break;
        r = next;
      }
      const double lambda = std::exp(-I(r));
      const double px = lambda * u, py = lambda * v;
      c.position[t] = {px, py, bump.height(px, py)};
      c.normal[t] = bump.normal(px, py);
      c.scale[t] = float(lambda * tau);
      c.face[t] = heightFieldFace(meshN, meshN, -1, 1, -1, 1, px, py, c.barycentric[t]);
    }
  return c;
}

GeometryImageChart heightFieldBumpChart(const GaussianBump& bump, int N, int meshN) {
  GeometryImageChart c = emptyChart(N, N);
  const double tau = 2.0 / N;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const std::size_t t = std::size_t(y) * N + x;
      const double px = -1 + (x + 0.5) * tau, py = -1 + (y + 0.5) * tau;
      const Vec3 n = bump.normal(px, py);
      c.position[t] = {px, py, bump.height(px, py)};
      c.normal[t] = n;
      c.scale[t] = float(tau / std::sqrt(n.z));  // sqrt(1 + |∇H|²) = 1/n_z
      c.face[t] = heightFieldFace(meshN, meshN, -1, 1, -1, 1, px, py, c.barycentric[t]);
    }
  return c;
}

GeometryImageChart sphereCapChart(const PlaneMap& map, int N, bool compensate) {
  GeometryImageChart c = emptyChart(N, N);
  const double tau = map.side / N, capZ = std::cos(M_PI / 3);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const std::size_t t = std::size_t(y) * N + x;
      const std::complex<double> z(map.lo.x + (x + 0.5) * tau, map.lo.y + (y + 0.5) * tau);
      const std::complex<double> w = map.w(z);
      const double w2 = std::norm(w);
      const Vec3 p{2 * w.real() / (1 + w2), 2 * w.imag() / (1 + w2), (1 - w2) / (1 + w2)};
      if (p.z < capZ) continue;
      c.position[t] = p;
      c.normal[t] = p;
      c.scale[t] = compensate ? float(tau * map.stretch(z) * 2 / (1 + w2)) : 1.f;
      c.face[t] = 0;
    }
  return c;
}

double distanceToLines(Vec3 p, const std::vector<Polyline>& lines) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& l : lines) {
    const auto& v = l.vertices;
    const std::size_t n = v.size(), segments = l.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec3 a = v[i].position, b = v[(i + 1) % n].position, ab = b - a;
      const double len2 = dot(ab, ab);
      const double s = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, norm(a + ab * s - p));
    }
    if (n == 1) best = std::min(best, norm(v[0].position - p));
  }
  return best;
}

}  // namespace photic::testing
