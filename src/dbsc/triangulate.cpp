// Triangulation of a disk B-spline curve's region over its (t, u)
// parameterisation (SPEC §5.3): a strip along t (closed round the loop for a
// closed curve), fans at round caps, pushed rows at square caps.
#include "envelope_samples.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"

namespace photic {

namespace {

using dbsc_detail::Sample;

constexpr int kColumns = 5;  // u = -1, -0.5, 0, 0.5, 1

int addVertex(StrokeMesh& mesh, Vec2 position, double t, double u) {
  mesh.positions.push_back(position);
  mesh.tu.push_back({t, u});
  return int(mesh.positions.size()) - 1;
}

void addTriangle(StrokeMesh& mesh, int a, int b, int c) { mesh.triangles.insert(mesh.triangles.end(), {a, b, c}); }

// Fan from `centre` over the arc from vertex `from` to vertex `to` (passing
// direction `through`), u running linearly in angle from uFrom to uTo.
void fan(StrokeMesh& mesh, const Sample& s, int centre, int from, int to, double uFrom, double uTo, Vec2 through,
         double tolerance) {
  std::vector<Vec2> arc;
  dbsc_detail::appendArc(s.disk.centre, s.disk.radius, mesh.positions[std::size_t(from)],
                         mesh.positions[std::size_t(to)], through, tolerance, arc);
  int previous = from;
  const double steps = double(arc.size() + 1);
  for (std::size_t i = 0; i < arc.size(); ++i) {
    const int v = addVertex(mesh, arc[i], s.t, uFrom + (uTo - uFrom) * double(i + 1) / steps);
    addTriangle(mesh, centre, previous, v);
    previous = v;
  }
  addTriangle(mesh, centre, previous, to);
}

}  // namespace

namespace {

// The strip's rows (kColumns vertices each) at the given samples, quads
// between consecutive rows; `wrap` joins the last row to the first as well.
void strip(StrokeMesh& mesh, const std::vector<const Sample*>& rows, bool wrap) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Sample& s = *rows[i];
    for (int j = 0; j < kColumns; ++j) {
      const double u = -1 + 2.0 * j / (kColumns - 1);
      addVertex(mesh, dbsc_detail::interiorPoint(s.disk, s.envelope, u), s.t, u);
    }
  }
  const int count = int(rows.size());
  for (int i = 1; i < count + (wrap ? 1 : 0); ++i) {
    const int base = (i - 1) * kColumns, next = (i % count) * kColumns;
    for (int j = 0; j + 1 < kColumns; ++j) {
      const int a = base + j, b = next + j, c = b + 1, d = a + 1;
      addTriangle(mesh, a, c, b);
      addTriangle(mesh, a, d, c);
    }
  }
}

// A square cap: the row starting at vertex `row` pushed out by r along
// `outward`, and two triangles per pair of neighbours, oriented as the strip
// (the pushed row is the next row at the end, the previous one at the start).
void squareCap(StrokeMesh& mesh, const Sample& s, int row, Vec2 outward, bool atEnd) {
  if (!(s.disk.radius > 0)) return;
  const Vec2 push = (s.disk.radius / norm(outward)) * outward;
  const int pushed = int(mesh.positions.size());
  for (int j = 0; j < kColumns; ++j) {
    const Vec2 tu = mesh.tu[std::size_t(row + j)];
    addVertex(mesh, mesh.positions[std::size_t(row + j)] + push, tu.x, tu.y);
  }
  const int from = atEnd ? row : pushed, to = atEnd ? pushed : row;
  for (int j = 0; j + 1 < kColumns; ++j) {
    const int a = from + j, b = to + j, c = b + 1, d = a + 1;
    addTriangle(mesh, a, c, b);
    addTriangle(mesh, a, d, c);
  }
}

}  // namespace

StrokeMesh triangulate(const DiskBSpline& curve, double tolerance, CapStyle cap) {
  dbsc_detail::checkTolerance("triangulation", curve, tolerance);
  const dbsc_detail::Pieces pieces = dbsc_detail::decompose(curve);
  std::vector<Sample> samples = dbsc_detail::sampleEnvelope(pieces, tolerance);
  if (curve.closed) {
    // The seam row at b: the positions of the row at a, t = b.
    const double b = samples.back().t;
    samples.back() = samples.front();
    samples.back().t = b;
  }
  StrokeMesh mesh;
  std::vector<const Sample*> rows;
  for (const Sample& s : samples)
    if (s.envelope.valid) rows.push_back(&s);
  if (rows.empty()) {
    const Sample& big = dbsc_detail::largestDisk(samples);
    const Vec2 c = big.disk.centre;
    const int centre = addVertex(mesh, c, big.t, 0);
    const int right = addVertex(mesh, c + Vec2{big.disk.radius, 0}, big.t, -1);
    const int left = addVertex(mesh, c - Vec2{big.disk.radius, 0}, big.t, 0);
    fan(mesh, big, centre, right, left, -1, 0, {0, 1}, tolerance);
    fan(mesh, big, centre, left, right, 0, 1, {0, -1}, tolerance);
    return mesh;
  }
  // A closed curve whose seam has no envelope point joins its last row to
  // its first across the gap.
  const bool wrap = curve.closed && !(rows.front() == &samples.front() && rows.back() == &samples.back());
  strip(mesh, rows, wrap);
  mesh.stripVertices = int(mesh.positions.size());
  if (curve.closed) return mesh;
  const int lastRow = int(rows.size() - 1) * kColumns;
  const Sample &first = *rows.front(), &last = *rows.back();
  if (cap == CapStyle::Round) {
    fan(mesh, last, lastRow + 2, lastRow + kColumns - 1, lastRow, 1, -1, last.disk.dcentre, tolerance);
    fan(mesh, first, 2, 0, kColumns - 1, -1, 1, -1.0 * first.disk.dcentre, tolerance);
  } else if (cap == CapStyle::Square) {
    squareCap(mesh, last, lastRow, last.disk.dcentre, true);
    squareCap(mesh, first, 0, -1.0 * first.disk.dcentre, false);
  }
  return mesh;
}

}  // namespace photic
