// Marching cubes over a sampled volume (SPEC §1.7, docs/volumes.md): the
// geometry stage needs shared vertices, so there is one vertex per crossed
// grid edge, made once by the z-level that owns the edge, and every cube
// looks its vertices up instead of making its own.
//
// Three passes, each parallel over z and each writing only its own level's or
// slab's buffers, concatenated in z order, so the mesh is the same bytes for
// any thread count:
//   1. inside and valid bits of every sample, 64 samples a word;
//   2. per level, the crossed edges it owns (x and y edges in its plane, z
//      edges up to the next plane), in row order, with their positions;
//   3. per slab of cubes, the cubes whose eight bits differ, found a word at
//      a time, polygonised and triangulated.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../core/parallel.h"
#include "cube_polygons.h"
#include "photic/core/error.h"
#include "photic/volume/isosurface.h"

namespace photic {

namespace {

// A vertex is kept this fraction of an edge away from the edge's ends. A
// sample exactly at the isovalue counts as inside, so the level touches it
// only from the outside: moving the vertex off the corner is that rule made
// geometric, keeps the vertices of the edges meeting there distinct (no
// zero-area face) and leaves the surface's topology the one the signs give.
constexpr double kEndMargin = 1e-3;

using Word = std::uint64_t;

// The coarse grid: every step-th sample along each axis, and the last sample
// of the axis as well, so a partial last cell is kept (narrower), and the
// surface reaches the volume's border at any step.
struct Grid {
  const Volume& volume;
  double isovalue;
  std::array<std::vector<int>, 3> index;  // coarse coordinate → sample index, per axis
  std::array<int, 3> n{};
  int words = 0;  // per row of bits
  std::vector<Word> inside, valid;

  float value(int i, int j, int k) const { return volume.at(index[0][i], index[1][j], index[2][k]); }
  const Word* insideRow(int j, int k) const { return &inside[rowOffset(j, k)]; }
  const Word* validRow(int j, int k) const { return &valid[rowOffset(j, k)]; }
  std::size_t rowOffset(int j, int k) const { return (std::size_t(k) * n[1] + j) * words; }
};

std::vector<int> coarseIndices(int samples, int step) {
  std::vector<int> out;
  for (int i = 0; i < samples - 1; i += step) out.push_back(i);
  out.push_back(samples - 1);
  return out;
}

// Word w of a row shifted down by one sample: bit i says what sample i + 1 is.
Word nextSample(const Word* row, int w, int words) {
  return (row[w] >> 1) | (w + 1 < words ? row[w + 1] << 63 : 0);
}

void fillBits(Grid& g) {
  const std::size_t rows = std::size_t(g.n[1]) * g.n[2];
  g.inside.assign(rows * g.words, 0);
  g.valid.assign(rows * g.words, 0);
  detail::parallelFor(std::size_t(g.n[2]), 1, [&](std::size_t k) {
    for (int j = 0; j < g.n[1]; ++j) {
      Word* in = &g.inside[g.rowOffset(j, int(k))];
      Word* ok = &g.valid[g.rowOffset(j, int(k))];
      for (int i = 0; i < g.n[0]; ++i) {
        const double v = g.value(i, j, int(k));
        // Infinite samples are dropped with NaN ones: a crossing point
        // between them and anything else is not defined.
        const Word bit = Word(1) << (i & 63);
        if (std::isfinite(v)) ok[i >> 6] |= bit;
        if (v >= g.isovalue) in[i >> 6] |= bit;
      }
    }
  });
}

// The crossed edges a level owns, in order of (row, sample, axis); the key of
// an edge in its row is 3 · sample + axis.
struct Level {
  std::vector<int> rowStart;  // n[1] + 1
  std::vector<int> keys;
  std::vector<Vec3> positions;
};

Vec3 edgeVertex(const Grid& g, std::array<int, 3> p, int axis) {
  std::array<int, 3> q = p;
  ++q[axis];
  const double v0 = g.value(p[0], p[1], p[2]), v1 = g.value(q[0], q[1], q[2]);
  const double t = std::clamp((g.isovalue - v0) / (v1 - v0), kEndMargin, 1 - kEndMargin);
  std::array<double, 3> x{double(g.index[0][p[0]]), double(g.index[1][p[1]]), double(g.index[2][p[2]])};
  x[axis] += t * (g.index[axis][q[axis]] - x[axis]);
  return g.volume.worldPosition(x[0], x[1], x[2]);
}

Level levelVertices(const Grid& g, int k) {
  Level level;
  level.rowStart.reserve(g.n[1] + 1);
  std::vector<Word> cross[3];
  for (auto& c : cross) c.assign(g.words, 0);
  for (int j = 0; j < g.n[1]; ++j) {
    level.rowStart.push_back(int(level.keys.size()));
    const Word* in = g.insideRow(j, k);
    const Word* ok = g.validRow(j, k);
    for (int w = 0; w < g.words; ++w) {
      cross[0][w] = (in[w] ^ nextSample(in, w, g.words)) & ok[w] & nextSample(ok, w, g.words);
      cross[1][w] = cross[2][w] = 0;
    }
    // The row above (y) and the plane above (z), when there is one.
    const std::array<bool, 3> has{true, j + 1 < g.n[1], k + 1 < g.n[2]};
    for (int axis = 1; axis < 3; ++axis) {
      if (!has[axis]) continue;
      const Word* in2 = axis == 1 ? g.insideRow(j + 1, k) : g.insideRow(j, k + 1);
      const Word* ok2 = axis == 1 ? g.validRow(j + 1, k) : g.validRow(j, k + 1);
      for (int w = 0; w < g.words; ++w) cross[axis][w] = (in[w] ^ in2[w]) & ok[w] & ok2[w];
    }
    for (int w = 0; w < g.words; ++w) {
      for (Word any = cross[0][w] | cross[1][w] | cross[2][w]; any; any &= any - 1) {
        const int b = std::countr_zero(any);
        const int i = w * 64 + b;
        for (int axis = 0; axis < 3; ++axis) {
          if (!((cross[axis][w] >> b) & 1)) continue;
          level.keys.push_back(3 * i + axis);
          level.positions.push_back(edgeVertex(g, {i, j, k}, axis));
        }
      }
    }
  }
  level.rowStart.push_back(int(level.keys.size()));
  return level;
}

// A slab's faces; indices ≥ 0 are edge vertices, −1 − c the slab's centre c.
struct Slab {
  std::vector<std::array<int, 3>> faces;
  std::vector<Vec3> centres;
};

class SlabMarcher {
 public:
  SlabMarcher(const Grid& g, const std::vector<Level>& levels, const std::vector<int>& levelOffset,
              const std::vector<Vec3>& positions, int k, Slab& out)
      : g_(g), levels_(levels), levelOffset_(levelOffset), positions_(positions), k_(k), out_(out) {}

  void run() {
    std::vector<Word> any(g_.words), all(g_.words), ok(g_.words);
    for (int j = 0; j + 1 < g_.n[1]; ++j) {
      for (int w = 0; w < g_.words; ++w) {
        any[w] = 0;
        all[w] = ok[w] = ~Word(0);
      }
      for (int c = 0; c < 4; ++c) {
        const Word* in = g_.insideRow(j + (c & 1), k_ + (c >> 1));
        const Word* valid = g_.validRow(j + (c & 1), k_ + (c >> 1));
        for (int w = 0; w < g_.words; ++w) {
          any[w] |= in[w];
          all[w] &= in[w];
          ok[w] &= valid[w];
        }
      }
      // A cube is skipped when its eight bits agree or one of its samples is
      // invalid; the valid bits past the row's end are clear, so the last
      // sample of a row starts no cube.
      for (int w = 0; w < g_.words; ++w) {
        const Word mixed = (any[w] | nextSample(any.data(), w, g_.words)) & ~(all[w] & nextSample(all.data(), w, g_.words));
        for (Word m = mixed & ok[w] & nextSample(ok.data(), w, g_.words); m; m &= m - 1)
          cube(w * 64 + std::countr_zero(m), j);
      }
    }
  }

 private:
  int edgeVertexIndex(int i, int j, int edge) const {
    const int start = detail::cubeEdgeStart(edge);
    const int level = k_ + (start >> 2), row = j + ((start >> 1) & 1);
    const Level& l = levels_[level];
    const int key = 3 * (i + (start & 1)) + detail::cubeEdgeAxis(edge);
    const auto first = l.keys.begin() + l.rowStart[row], last = l.keys.begin() + l.rowStart[row + 1];
    return levelOffset_[level] + int(std::lower_bound(first, last, key) - l.keys.begin());
  }

  void cube(int i, int j) {
    std::array<float, 8> v;
    int code = 0;
    for (int c = 0; c < 8; ++c) {
      v[c] = g_.value(i + (c & 1), j + ((c >> 1) & 1), k_ + (c >> 2));
      if (double(v[c]) >= g_.isovalue) code |= 1 << c;
    }
    const detail::CubePolygons* polygons = detail::cachedPolygons(code);
    detail::CubePolygons decided;
    if (!polygons) {
      const std::uint8_t ambiguous = detail::ambiguousFaces(code);
      decided = detail::polygonise(code, detail::joinedFaces(v, g_.isovalue, ambiguous));
      polygons = &decided;
    }
    for (int p = 0; p < polygons->count; ++p) {
      const int first = polygons->start[p], n = polygons->start[p + 1] - first;
      std::array<int, 12> ids;
      std::array<Vec3, 12> points;
      for (int m = 0; m < n; ++m) {
        ids[m] = edgeVertexIndex(i, j, polygons->edges[first + m]);
        points[m] = positions_[ids[m]];
      }
      if ((polygons->centred >> p) & 1) {
        fan(ids.data(), points.data(), n);
        continue;
      }
      std::array<std::array<int, 3>, 10> triangles;
      const int count = detail::triangulatePolygon(points.data(), n, triangles.data());
      for (int t = 0; t < count; ++t) out_.faces.push_back({ids[triangles[t][0]], ids[triangles[t][1]], ids[triangles[t][2]]});
    }
  }

  void fan(const int* ids, const Vec3* points, int n) {
    Vec3 centre;
    for (int m = 0; m < n; ++m) centre += points[m];
    out_.centres.push_back(centre / n);
    const int c = -int(out_.centres.size());
    for (int m = 0; m < n; ++m) out_.faces.push_back({ids[m], ids[(m + 1) % n], c});
  }

  const Grid& g_;
  const std::vector<Level>& levels_;
  const std::vector<int>& levelOffset_;
  const std::vector<Vec3>& positions_;
  int k_;
  Slab& out_;
};

// Drops vertices no face uses: the crossed edges whose every cube has an
// invalid sample.
void dropUnusedVertices(TriMesh& mesh) {
  std::vector<int> remap(mesh.positions.size(), -1);
  for (const auto& f : mesh.faces)
    for (int v : f) remap[v] = 0;
  if (std::find(remap.begin(), remap.end(), -1) == remap.end()) return;
  int n = 0;
  for (std::size_t v = 0; v < remap.size(); ++v)
    if (remap[v] == 0) {
      mesh.positions[n] = mesh.positions[v];
      remap[v] = n++;
    }
  mesh.positions.resize(n);
  for (auto& f : mesh.faces)
    for (int& v : f) v = remap[v];
}

}  // namespace

TriMesh isosurface(const Volume& volume, double isovalue, const IsosurfaceOptions& options) {
  if (options.step < 1) throw ParameterError("isosurface step must be at least 1, not " + std::to_string(options.step));
  if (options.smoothingIterations < 0)
    throw ParameterError("isosurface smoothing iterations must be at least 0, not " +
                         std::to_string(options.smoothingIterations));
  if (volume.values.size() != volume.voxelCount())
    throw ParameterError("isosurface: the volume holds " + std::to_string(volume.values.size()) +
                         " values, not the " + std::to_string(volume.voxelCount()) + " of its dimensions");
  TriMesh mesh;
  if (volume.dims[0] < 2 || volume.dims[1] < 2 || volume.dims[2] < 2) return mesh;
  Grid g{volume, isovalue, {}, {}, 0, {}, {}};
  for (int a = 0; a < 3; ++a) {
    g.index[a] = coarseIndices(volume.dims[a], options.step);
    g.n[a] = int(g.index[a].size());
  }
  g.words = (g.n[0] + 63) / 64;
  fillBits(g);

  std::vector<Level> levels(g.n[2]);
  detail::parallelFor(levels.size(), 1, [&](std::size_t k) { levels[k] = levelVertices(g, int(k)); });
  std::vector<int> levelOffset(levels.size() + 1, 0);
  for (std::size_t k = 0; k < levels.size(); ++k) levelOffset[k + 1] = levelOffset[k] + int(levels[k].keys.size());
  mesh.positions.reserve(levelOffset.back());
  for (const Level& l : levels) mesh.positions.insert(mesh.positions.end(), l.positions.begin(), l.positions.end());

  std::vector<Slab> slabs(g.n[2] - 1);
  detail::parallelFor(slabs.size(), 1, [&](std::size_t k) {
    SlabMarcher(g, levels, levelOffset, mesh.positions, int(k), slabs[k]).run();
  });
  std::size_t faceCount = 0;
  for (const Slab& s : slabs) faceCount += s.faces.size();
  mesh.faces.reserve(faceCount);
  for (const Slab& s : slabs) {
    const int centreOffset = int(mesh.positions.size());
    for (auto f : s.faces) {
      for (int& v : f)
        if (v < 0) v = centreOffset - 1 - v;
      mesh.faces.push_back(f);
    }
    mesh.positions.insert(mesh.positions.end(), s.centres.begin(), s.centres.end());
  }
  dropUnusedVertices(mesh);
  if (options.smoothingIterations > 0) taubinSmooth(mesh, options.smoothingIterations);
  return mesh;
}

}  // namespace photic
