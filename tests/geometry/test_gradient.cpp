// The per-vertex gradient operator (SPEC 1.4) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "support/analytic_meshes.h"

using namespace photic;
using photic::testing::heightField;
using photic::testing::icosphere;
using photic::testing::torus;

namespace {
// Per-vertex gradient of g (given per vertex) as a 3D vector.
std::vector<Vec3> vertexGradient3D(const Geometry& G, const std::vector<double>& g) {
  const auto& op = G.vertexGradient();
  const auto& fr = G.tangentFrames();
  std::vector<Vec3> out(G.vertexCount());
  for (std::size_t v = 0; v < out.size(); ++v) {
    double gu, gw;
    op.applyAt(g.data(), int(v), gu, gw);
    out[v] = gu * fr.u[v] + gw * fr.w[v];
  }
  return out;
}

// A planar, irregular triangulation in a tilted plane: obtuse and skinny faces included.
TriMesh tiltedIrregularPlane() {
  TriMesh m = heightField(14, 11, -1.3, 0.9, -0.7, 1.1, [](double, double) { return 0.0; }, 0.25, 7);
  const Vec3 a = normalized({1, 2, 0.5}), b0 = {0.3, -0.2, 1};
  const Vec3 b = normalized(b0 - dot(b0, a) * a), c = cross(a, b);
  for (auto& p : m.positions) p = Vec3{0.2, -0.4, 0.7} + p.x * a + p.y * b + p.z * c;
  return m;
}
}  // namespace

TEST(Gradient, LinearFunctionIsExactOnAnyPlanarTriangulation) {
  Geometry G(tiltedIrregularPlane());
  const Vec3 a{0.7, -1.9, 2.3};
  std::vector<double> g;
  for (const auto& p : G.mesh().positions) g.push_back(dot(a, p) + 0.25);
  const Vec3 n = G.faceNormals()[0];
  const Vec3 expected = a - dot(a, n) * n;  // the tangential part of the 3D gradient
  const auto grad = vertexGradient3D(G, g);
  for (std::size_t v = 0; v < grad.size(); ++v) EXPECT_LT(norm(grad[v] - expected), 1e-11) << "vertex " << v;
}

TEST(Gradient, LinearFunctionIsExactOnIrregularHeightFieldPlane) {
  // Same check with boundary vertices and a plane given as a height field z = 0.3x - 0.2y.
  Geometry G(heightField(9, 13, 0, 1, 0, 2, [](double x, double y) { return 0.3 * x - 0.2 * y; }, 0.4, 3));
  const Vec3 a{1.5, 0.5, -2.0};
  std::vector<double> g;
  for (const auto& p : G.mesh().positions) g.push_back(dot(a, p));
  const Vec3 n = normalized({-0.3, 0.2, 1});
  const Vec3 expected = a - dot(a, n) * n;
  for (const Vec3& gv : vertexGradient3D(G, g)) EXPECT_LT(norm(gv - expected), 1e-11);
}

namespace {
// Smooth test function on R³ and its gradient.
double F(Vec3 p) { return std::sin(1.3 * p.x) + p.y * p.z + 0.5 * p.z * p.z; }
Vec3 gradF(Vec3 p) { return {1.3 * std::cos(1.3 * p.x), p.z, p.y + p.z}; }

struct Sample {
  double h, error;
};

// Max error of the vertex gradient of F restricted to the surface, against the
// exact surface gradient (∇F minus its normal component, exact normal).
Sample gradientError(const TriMesh& mesh, const std::function<Vec3(Vec3)>& exactNormal) {
  Geometry G{TriMesh(mesh)};
  std::vector<double> g;
  for (const auto& p : mesh.positions) g.push_back(F(p));
  const auto grad = vertexGradient3D(G, g);
  double err = 0;
  for (std::size_t v = 0; v < grad.size(); ++v) {
    const Vec3 p = mesh.positions[v], n = exactNormal(p);
    const Vec3 exact = gradF(p) - dot(gradF(p), n) * n;
    err = std::max(err, norm(grad[v] - exact));
  }
  return {G.meanEdgeLength(), err};
}

void expectConvergence(const char* name, const std::vector<Sample>& s, double minOrder) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double order = std::log(s[i - 1].error / s[i].error) / std::log(s[i - 1].h / s[i].h);
    std::printf("[%s] h=%.5f max error=%.3e order=%.2f\n", name, s[i].h, s[i].error, order);
    EXPECT_GT(order, minOrder) << name << " refinement " << i;
    EXPECT_LT(s[i].error, s[i - 1].error);
  }
}
}  // namespace

TEST(Gradient, ConvergesOnRefinedSpheres) {
  std::vector<Sample> s;
  for (int level = 2; level <= 5; ++level)
    s.push_back(gradientError(icosphere(level), [](Vec3 p) { return normalized(p); }));
  expectConvergence("sphere", s, 0.9);
}

TEST(Gradient, ConvergesOnRefinedTori) {
  const double R = 1.0, r = 0.4;
  auto normal = [&](Vec3 p) {
    const Vec3 c = R * normalized(Vec3{p.x, p.y, 0});
    return normalized(p - c);
  };
  std::vector<Sample> s;
  for (int n : {16, 32, 64, 128}) s.push_back(gradientError(torus(2 * n, n, R, r), normal));
  expectConvergence("torus", s, 0.9);
}
