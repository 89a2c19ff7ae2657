// Least-squares conformal maps (Lévy, Petitjean, Ray & Maillot 2002) for the
// geometry image's charts (SPEC §1.6, docs/geometry-images.md).
//
// A linear map of a triangle to the plane is conformal when it satisfies the
// Cauchy-Riemann equations u_x = v_y, u_y = -v_x in the triangle's own
// orthonormal 2D frame. With the frame's corner coordinates q_j and
// e_j = q_{j+2} - q_{j+1} (the edge opposite corner j, counter-clockwise),
// ∇f = Σ_j f_j rot90(e_j) / (2A), so the residuals are
//   r1 = u_x - v_y = Σ_j (-e_j.y u_j - e_j.x v_j) / (2A),
//   r2 = u_y + v_x = Σ_j ( e_j.x u_j - e_j.y v_j) / (2A),
// and the energy Σ_T A_T (r1² + r2²) is a sum of squares of rows scaled by
// 1 / (2 sqrt(A_T)). Its minimum is zero for any similarity that keeps the
// frame's orientation, so faces stay counter-clockwise in (u, v). Two pinned
// vertices remove the similarity's four degrees of freedom; the rest is the
// sparse least-squares problem min |M x - b|², solved through the normal
// equations MᵀM x = Mᵀb with Eigen's simplicial LDLᵀ.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "geometry_image_internal.h"
#include "photic/geometry/geometry_image.h"

namespace photic {
namespace detail {

LocalMesh localMesh(const TriMesh& mesh, const std::vector<int>& faces) {
  LocalMesh local;
  local.vertices.reserve(3 * faces.size());
  for (int f : faces)
    for (int v : mesh.faces[f]) local.vertices.push_back(v);
  std::sort(local.vertices.begin(), local.vertices.end());
  local.vertices.erase(std::unique(local.vertices.begin(), local.vertices.end()), local.vertices.end());
  local.triangles.reserve(faces.size());
  for (int f : faces) {
    std::array<int, 3> t;
    for (int i = 0; i < 3; ++i)
      t[i] = int(std::lower_bound(local.vertices.begin(), local.vertices.end(), mesh.faces[f][i]) -
                 local.vertices.begin());
    local.triangles.push_back(t);
  }
  return local;
}

namespace {

// The local vertices on boundary edges (edges used by one triangle), ascending.
std::vector<int> boundaryVertices(const LocalMesh& local) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * local.triangles.size());
  for (const auto& t : local.triangles)
    for (int i = 0; i < 3; ++i) edges.push_back(std::minmax(t[i], t[(i + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      out.push_back(edges[i].first);
      out.push_back(edges[i].second);
    }
    i = j;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The two pinned vertices: the pair of boundary vertices farthest apart in
// 3D, so the pins sit at the chart's two ends (pins close together let the
// free end swing and magnify rounding).
std::pair<int, int> farthestPair(const std::vector<Vec3>& positions, const LocalMesh& local) {
  std::vector<int> candidates = boundaryVertices(local);
  if (candidates.size() < 2) {
    candidates.resize(local.vertices.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = int(i);
  }
  std::pair<int, int> best{candidates[0], candidates[1]};
  double bestDistance = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Vec3 p = positions[local.vertices[candidates[i]]];
    for (std::size_t j = i + 1; j < candidates.size(); ++j) {
      const double d = squaredNorm(positions[local.vertices[candidates[j]]] - p);
      if (d > bestDistance) {
        bestDistance = d;
        best = {candidates[i], candidates[j]};
      }
    }
  }
  return best;
}

}  // namespace

std::vector<Vec2> conformalMap(const std::vector<Vec3>& positions, const LocalMesh& local, std::size_t lightFrom,
                               double lightWeight) {
  const int n = int(local.vertices.size());
  std::vector<Vec2> uv(n, Vec2{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
  if (n < 3 || local.triangles.empty()) return uv;
  const auto [pinA, pinB] = farthestPair(positions, local);
  const auto point = [&](int i) { return positions[local.vertices[i]]; };
  uv[pinA] = {0, 0};
  uv[pinB] = {norm(point(pinB) - point(pinA)), 0};

  // Unknowns: (u, v) of each free vertex, interleaved.
  std::vector<int> unknown(n, -1);
  int free = 0;
  for (int i = 0; i < n; ++i)
    if (i != pinA && i != pinB) unknown[i] = free++;

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(12 * local.triangles.size());
  std::vector<double> rhs(2 * local.triangles.size(), 0.0);
  int row = 0;
  for (std::size_t k = 0; k < local.triangles.size(); ++k) {
    const auto& t = local.triangles[k];
    const Vec3 p0 = point(t[0]), p1 = point(t[1]), p2 = point(t[2]);
    const Vec3 normal = cross(p1 - p0, p2 - p0);
    const double doubleArea = norm(normal);
    // A zero-area face has no frame and no conformality to keep.
    if (!(doubleArea > 0)) continue;
    const Vec3 x = normalized(p1 - p0), y = cross(normal / doubleArea, x);
    const Vec2 q[3] = {{0, 0}, {norm(p1 - p0), 0}, {dot(p2 - p0, x), dot(p2 - p0, y)}};
    const double weight = (k < lightFrom ? 1 : lightWeight) / std::sqrt(2 * doubleArea);  // 1 / (2 sqrt(A))
    for (int j = 0; j < 3; ++j) {
      const Vec2 e = q[(j + 2) % 3] - q[(j + 1) % 3];
      // Row r1: (-e.y) u_j + (-e.x) v_j; row r2: (e.x) u_j + (-e.y) v_j.
      const double cu[2] = {-e.y * weight, e.x * weight}, cv[2] = {-e.x * weight, -e.y * weight};
      const int k = unknown[t[j]];
      for (int r = 0; r < 2; ++r) {
        if (k >= 0) {
          entries.emplace_back(row + r, 2 * k, cu[r]);
          entries.emplace_back(row + r, 2 * k + 1, cv[r]);
        } else {
          rhs[row + r] -= cu[r] * uv[t[j]].x + cv[r] * uv[t[j]].y;
        }
      }
    }
    row += 2;
  }
  Eigen::SparseMatrix<double> M(row, 2 * free);
  M.setFromTriplets(entries.begin(), entries.end());
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), row);
  Eigen::SparseMatrix<double> normalMatrix = M.transpose() * M;
  Eigen::VectorXd normalRhs = M.transpose() * b;
  // An unknown no row reads (a vertex of zero-area faces only) would make the
  // system singular: it is tied to 0 and then set to its neighbours' mean.
  std::vector<std::uint8_t> unread(2 * free, 0);
  for (int k = 0; k < 2 * free; ++k)
    if (normalMatrix.coeff(k, k) == 0) {
      unread[k] = 1;
      normalMatrix.coeffRef(k, k) = 1;
      normalRhs[k] = 0;
    }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normalMatrix);
  if (solver.info() != Eigen::Success) return uv;
  const Eigen::VectorXd solution = solver.solve(normalRhs);
  for (int i = 0; i < n; ++i)
    if (unknown[i] >= 0) uv[i] = {solution[2 * unknown[i]], solution[2 * unknown[i] + 1]};

  for (const auto& t : local.triangles)
    for (int j = 0; j < 3; ++j) {
      const int k = unknown[t[j]];
      if (k < 0 || !unread[2 * k]) continue;
      const Vec2 a = uv[t[(j + 1) % 3]], c = uv[t[(j + 2) % 3]];
      uv[t[j]] = 0.5 * (a + c);
    }

  // The energy favours the frames' orientation; a chart whose signed area
  // still came out negative (it cannot in exact arithmetic) is mirrored.
  double signedArea = 0;
  for (const auto& t : local.triangles) {
    const Vec2 a = uv[t[1]] - uv[t[0]], c = uv[t[2]] - uv[t[0]];
    signedArea += a.x * c.y - a.y * c.x;
  }
  if (signedArea < 0)
    for (Vec2& p : uv) p.y = -p.y;
  return uv;
}

}  // namespace detail

std::vector<Vec2> leastSquaresConformalMap(const TriMesh& mesh, const std::vector<int>& faces) {
  std::vector<Vec2> uv(mesh.positions.size(),
                       Vec2{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
  const detail::LocalMesh local = detail::localMesh(mesh, faces);
  const std::vector<Vec2> map = detail::conformalMap(mesh.positions, local);
  for (std::size_t i = 0; i < local.vertices.size(); ++i) uv[local.vertices[i]] = map[i];
  return uv;
}

}  // namespace photic
