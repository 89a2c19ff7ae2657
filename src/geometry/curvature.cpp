// Per-vertex curvature after Rusinkiewicz 2004 (see curvature.h).
#include <cmath>

#include "../core/parallel.h"
#include "geometry_internal.h"

namespace photic::detail {

namespace {
struct FaceForm {
  Vec3 u, w;           // orthonormal frame in the face plane
  double e, f, g;      // II in that frame
};

// Least squares fit of II = [[e,f],[f,g]] to II·(x_i, y_i) = (du_i, dw_i) for
// the three edges: the normal equations of the 6×3 system, solved directly.
FaceForm fitFace(const TriMesh& mesh, const std::vector<Vec3>& normals, const Vec3& N, int face) {
  const auto& c = mesh.faces[face];
  FaceForm F;
  F.u = normalized(mesh.positions[c[1]] - mesh.positions[c[0]]);
  F.w = cross(N, F.u);
  double m[3][3] = {}, r[3] = {};
  for (int i = 0; i < 3; ++i) {
    const int a = c[i], b = c[(i + 1) % 3];
    const Vec3 edge = mesh.positions[b] - mesh.positions[a], dn = normals[b] - normals[a];
    const double x = dot(edge, F.u), y = dot(edge, F.w), du = dot(dn, F.u), dw = dot(dn, F.w);
    // Rows (x, y, 0) → du and (0, x, y) → dw.
    m[0][0] += x * x;
    m[0][1] += x * y;
    m[1][1] += x * x + y * y;
    m[1][2] += x * y;
    m[2][2] += y * y;
    r[0] += x * du;
    r[1] += y * du + x * dw;
    r[2] += y * dw;
  }
  m[1][0] = m[0][1];
  m[2][1] = m[1][2];
  // Cramer's rule on the symmetric 3×3 system (m[0][2] = m[2][0] = 0).
  auto det3 = [&](const double (&a)[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double full[3][3] = {{m[0][0], m[0][1], 0}, {m[1][0], m[1][1], m[1][2]}, {0, m[2][1], m[2][2]}};
  const double D = det3(full);
  if (!(std::abs(D) > 1e-300)) {  // degenerate face: contributes a zero form
    F.e = F.f = F.g = 0;
    return F;
  }
  double sol[3];
  for (int k = 0; k < 3; ++k) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] = j == k ? r[i] : full[i][j];
    sol[k] = det3(a) / D;
  }
  F.e = sol[0];
  F.f = sol[1];
  F.g = sol[2];
  return F;
}
}  // namespace

Curvatures estimateCurvatures(const TriMesh& mesh, const MeshTopology& topo, const std::vector<Vec3>& faceNormals,
                              const std::vector<Vec3>& vertexNormals, const TangentFrames& frames,
                              const std::vector<std::array<double, 3>>& cornerAreas,
                              const std::vector<double>& vertexAreas) {
  const std::size_t F = mesh.faces.size(), V = mesh.positions.size();
  std::vector<FaceForm> form(F);
  parallelFor(F, 2048, [&](std::size_t f) { form[f] = fitFace(mesh, vertexNormals, faceNormals[f], int(f)); });

  Curvatures C;
  C.e.assign(V, 0);
  C.f.assign(V, 0);
  C.g.assign(V, 0);
  C.k1.assign(V, 0);
  C.k2.assign(V, 0);
  C.d1.assign(V, Vec3{});
  C.d2.assign(V, Vec3{});
  parallelFor(V, 1024, [&](std::size_t v) {
    const Vec3 n = vertexNormals[v], uv = frames.u[v], wv = frames.w[v];
    double e = 0, f = 0, g = 0;
    // The form re-expressed in (u_v, w_v): II_v(a, b) = aᵀ II_T b with a, b
    // the vertex axes in rotated face coordinates.
    forEachFaceInVertexFrame(
        mesh, topo, faceNormals, vertexNormals, frames, cornerAreas, vertexAreas, v,
        [&](int t) { return std::pair{form[t].u, form[t].w}; },
        [&](int t, double weight, Vec2 a, Vec2 b) {
          const FaceForm& Ff = form[t];
          auto form2 = [&](Vec2 x, Vec2 y) { return x.x * (Ff.e * y.x + Ff.f * y.y) + x.y * (Ff.f * y.x + Ff.g * y.y); };
          e += weight * form2(a, a);
          f += weight * form2(a, b);
          g += weight * form2(b, b);
        });
    C.e[v] = e;
    C.f[v] = f;
    C.g[v] = g;
    // Eigen-decomposition of the symmetric 2×2 shape operator.
    const double mean = 0.5 * (e + g), half = 0.5 * (e - g), root = std::sqrt(half * half + f * f);
    C.k1[v] = mean + root;
    C.k2[v] = mean - root;
    // Eigenvector of k1: (f, k1 - e) or (k1 - g, f), whichever is better conditioned.
    double x = f, y = C.k1[v] - e;
    if (x * x + y * y < 1e-30) {
      x = C.k1[v] - g;
      y = f;
    }
    if (x * x + y * y < 1e-30) {  // umbilic: any direction is principal
      x = 1;
      y = 0;
    }
    const Vec3 d = normalized(x * uv + y * wv);
    C.d1[v] = d;
    C.d2[v] = cross(n, d);
  });
  return C;
}

}  // namespace photic::detail
