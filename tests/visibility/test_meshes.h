// Hand-built meshes and lines for the visibility tests: a UV sphere, a flat
// quad grid and a torus, each a grid of quads (two triangles per quad) so a
// test can walk a row of faces and lay a line exactly on the surface.
#pragma once
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "photic/lines/LineSet.h"
#include "photic/mesh/TriMesh.h"

namespace photic::testmesh {

constexpr double kPi = 3.14159265358979323846;

// A mesh whose faces are (partly) a grid of nu × rows quads. Quad (i, j) has
// the corners c(i,j), c(i+1,j), c(i+1,j+1), c(i,j+1), counter-clockwise from
// outside, split into the triangles A = (00, 10, 11) and B = (00, 11, 01).
struct GridMesh {
  TriMesh mesh;
  int nu = 0, rows = 0;
  bool wrapU = false;
  std::vector<int> corner;     // (nu + 1) × (rows + 1) vertex indices (wrapped columns repeat)
  std::vector<int> quadFaceA;  // nu × rows: index of triangle A; B is A + 1

  int c(int i, int j) const { return corner[static_cast<std::size_t>(j * (nu + 1) + i)]; }
  int faceA(int i, int j) const { return quadFaceA[static_cast<std::size_t>(j * nu + i)]; }
};

inline void addQuadGrid(GridMesh& g) {
  g.quadFaceA.assign(static_cast<std::size_t>(g.nu * g.rows), -1);
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.nu; ++i) {
      g.quadFaceA[static_cast<std::size_t>(j * g.nu + i)] = static_cast<int>(g.mesh.faces.size());
      g.mesh.faces.push_back({g.c(i, j), g.c(i + 1, j), g.c(i + 1, j + 1)});
      g.mesh.faces.push_back({g.c(i, j), g.c(i + 1, j + 1), g.c(i, j + 1)});
    }
}

// A flat grid in the plane z = height over [-half, half]², normal +z.
inline GridMesh plane(double half, int n, double height = 0) {
  GridMesh g;
  g.nu = g.rows = n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      g.corner.push_back(static_cast<int>(g.mesh.positions.size()));
      g.mesh.positions.push_back({-half + 2 * half * i / n, -half + 2 * half * j / n, height});
    }
  addQuadGrid(g);
  return g;
}

// A UV sphere with single pole vertices: `stacks` latitude bands, `slices`
// longitude columns. Grid rows run from the south pole northward, so the grid
// covers the bands between the rings and the two polar caps are fans.
inline GridMesh uvSphere(Vec3 center, double radius, int stacks, int slices) {
  GridMesh g;
  g.nu = slices;
  g.rows = stacks - 2;
  g.wrapU = true;
  auto& m = g.mesh;
  auto at = [&](double theta, double phi) {
    return center + radius * Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  };
  const int south = 0;
  m.positions.push_back(center + Vec3{0, 0, -radius});
  // ring r = 1 .. stacks-1 counted from the south pole
  std::vector<int> ringStart;
  for (int r = 1; r < stacks; ++r) {
    ringStart.push_back(static_cast<int>(m.positions.size()));
    double theta = kPi - kPi * r / stacks;
    for (int i = 0; i < slices; ++i) m.positions.push_back(at(theta, 2 * kPi * i / slices));
  }
  const int north = static_cast<int>(m.positions.size());
  m.positions.push_back(center + Vec3{0, 0, radius});
  for (int j = 0; j <= g.rows; ++j)
    for (int i = 0; i <= slices; ++i) g.corner.push_back(ringStart[static_cast<std::size_t>(j)] + i % slices);
  addQuadGrid(g);
  const int first = ringStart.front(), last = ringStart.back();
  for (int i = 0; i < slices; ++i) {
    int i1 = (i + 1) % slices;
    m.faces.push_back({south, first + i1, first + i});
    m.faces.push_back({north, last + i, last + i1});
  }
  return g;
}

// A torus around the z axis: major radius R, tube radius r; u runs around the
// axis, v around the tube.
inline GridMesh torus(double R, double r, int nu, int nv) {
  GridMesh g;
  g.nu = nu;
  g.rows = nv;
  g.wrapU = true;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      double phi = 2 * kPi * i / nu, psi = 2 * kPi * j / nv;
      g.mesh.positions.push_back(
          {(R + r * std::cos(psi)) * std::cos(phi), (R + r * std::cos(psi)) * std::sin(phi), r * std::sin(psi)});
    }
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) g.corner.push_back((j % nv) * nu + i % nu);
  addQuadGrid(g);
  return g;
}

// Appends b to a (indices shifted).
inline void append(TriMesh& a, const TriMesh& b) {
  const int base = static_cast<int>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto f : b.faces) a.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
}

inline Vec3 faceNormal(const TriMesh& m, int f) {
  const auto& t = m.faces[static_cast<std::size_t>(f)];
  return normalized(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
}

inline Vec3 centroid(const TriMesh& m, int f) {
  const auto& t = m.faces[static_cast<std::size_t>(f)];
  return (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
}

// Mean length over the unique edges.
inline double meanEdgeLength(const TriMesh& m) {
  std::map<std::pair<int, int>, double> edges;
  for (const auto& t : m.faces)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}] = norm(m.positions[a] - m.positions[b]);
    }
  double sum = 0;
  for (const auto& [e, len] : edges) sum += len;
  return edges.empty() ? 0 : sum / static_cast<double>(edges.size());
}

// A line that runs through the faces of grid row j exactly on the mesh: the
// centroid of each triangle alternates with the midpoint of the edge it shares
// with the next one (B_i, A_i, B_{i+1}, ...), so every vertex lies on a face
// and every segment inside one. Each vertex carries the face of its following
// segment. Closed when the grid wraps in u.
inline Polyline stripLine(const GridMesh& g, int j) {
  const auto& m = g.mesh;
  Polyline line;
  line.closed = g.wrapU;
  auto vertex = [&](Vec3 p, int face) {
    line.vertices.push_back({p, faceNormal(m, face), 1.0, face});
  };
  for (int i = 0; i < g.nu; ++i) {
    int a = g.faceA(i, j), b = a + 1;
    vertex(centroid(m, b), b);
    vertex(0.5 * (m.positions[g.c(i, j)] + m.positions[g.c(i + 1, j + 1)]), a);
    vertex(centroid(m, a), a);
    if (i + 1 < g.nu || g.wrapU) {
      int nextB = g.faceA((i + 1) % g.nu, j) + 1;
      vertex(0.5 * (m.positions[g.c(i + 1, j)] + m.positions[g.c(i + 1, j + 1)]), nextB);
    }
  }
  return line;
}

// A straight line a→b with `segments` equal segments; vertex k carries face k
// and gradientMagnitude = its parameter along the line, so tests can check
// what the split vertices interpolate.
inline Polyline straightLine(Vec3 a, Vec3 b, int segments, Vec3 normal = {0, 0, 1}) {
  Polyline line;
  for (int k = 0; k <= segments; ++k) {
    double t = static_cast<double>(k) / segments;
    // alternate the normals so that interpolated ones are visibly renormalised
    Vec3 n = k % 2 == 0 ? normal : normalized(normal + Vec3{0.5, 0, 0});
    line.vertices.push_back({a + (b - a) * t, n, t, k});
  }
  return line;
}

inline double lengthOf(const Polyline& line) {
  double len = 0;
  const auto& v = line.vertices;
  for (std::size_t i = 1; i < v.size(); ++i) len += norm(v[i].position - v[i - 1].position);
  if (line.closed && v.size() > 1) len += norm(v.front().position - v.back().position);
  return len;
}

}  // namespace photic::testmesh
