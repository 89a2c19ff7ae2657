// Pairwise affinities of stroke samples (SPEC 4.2): the circular-arc and the
// figure-8 measure, and the sparse symmetric W over every pair within a radius.
#include "photic/strokes/affinity.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "../core/parallel.h"
#include "checks.h"

namespace photic {

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// θ / sin θ, the arc-to-chord ratio. Near θ = 0 the quotient is 0/0 at the
// limit, so below 1e-4 its series 1 + θ²/6 + 7θ⁴/360 stands in: the next term,
// 31θ⁶/15120, is below 1e-26 there, and the value is exactly 1 at θ = 0.
double arcToChord(double theta) {
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    return 1 + t2 / 6 + 7 * t2 * t2 / 360;
  }
  return theta / std::sin(theta);
}

}  // namespace

// The circle through p_i tangent to o_i and through p_j sees the chord under
// the central angle 2θ (tangent–chord angle), so c = 2r sin θ and l = 2rθ =
// c θ / sin θ. θ is taken with atan2(|o × c|, |o · c|): the same angle as
// acos(|o · ĉ|) in [0, π/2] (absolute values: o_i is undirected), but exact
// near 0, where acos of a cosine rounded to 1 loses every digit.
double arcLength(Vec2 pi, Vec2 oi, Vec2 pj) {
  const Vec2 chord = pj - pi;
  const double c = norm(chord);
  if (c == 0) return 0;
  const double theta = std::atan2(std::abs(cross(oi, chord)), std::abs(dot(oi, chord)));
  return c * arcToChord(theta);
}

double arcAffinity(Vec2 pi, Vec2 oi, Vec2 pj, Vec2 oj, double sigma) {
  const double alignment = dot(oi, oj);
  const double l = arcLength(pi, oi, pj) / sigma;
  return alignment * alignment * std::exp(-l * l);
}

// The offset term α·d_p/d_o is infinite where p_j lies straight off the
// tangent line (d_o = 0 < d_p), which sends the weight to 0; with α = 0 there
// is no offset term at all, so the weight stays exp(−d_o²/σ²) there.
double figure8Affinity(Vec2 pi, Vec2 oi, Vec2 pj, Vec2 oj, double sigma, double alpha) {
  const Vec2 d = pj - pi;
  const double along = std::abs(dot(oi, d)), off = std::abs(cross(oi, d));
  const double alignment = std::abs(dot(oi, oj));
  double term = along;
  if (alpha > 0 && off > 0) {
    if (along == 0) return 0;
    term += alpha * off / along;
  }
  const double x = term / sigma;
  return alignment * std::exp(-x * x);
}

namespace {

void validate(const AffinityParameters& params) {
  detail::requirePositive(params.sigma, "sigma");
  detail::requireNonNegative(params.alpha, "alpha");
  detail::requirePositive(params.radius, "radius");
}

bool isFinite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// w(i → j) for the chosen measure: both take the angle at i, so neither is
// symmetric by itself.
double directedWeight(const StrokeSample& a, const StrokeSample& b, const AffinityParameters& params) {
  if (params.measure == AffinityMeasure::Figure8)
    return figure8Affinity(a.position, a.tangent, b.position, b.tangent, params.sigma, params.alpha);
  return arcAffinity(a.position, a.tangent, b.position, b.tangent, params.sigma);
}

// W_ij = sqrt(w(i → j) · w(j → i)) (affinity.h). The product commutes
// exactly in floating point, so W_ij and W_ji are the same bits.
double symmetricWeight(const StrokeSample& a, const StrokeSample& b, const AffinityParameters& params) {
  return std::sqrt(directedWeight(a, b, params) * directedWeight(b, a, params));
}

// The samples binned in a uniform grid of square cells (counting sort, each
// cell's members in ascending order): with cells at least `radius` wide, every
// sample within radius of p lies in the 3 × 3 cells around p's cell. The
// cells are exactly `radius` wide unless that would make far more cells than
// samples (a tiny radius over a large drawing); wider cells keep the search
// complete and the grid's memory linear in the samples.
class SampleGrid {
 public:
  SampleGrid(const std::vector<StrokeSample>& samples, double radius) {
    double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
    for (const StrokeSample& s : samples) {
      if (!isFinite(s.position)) continue;
      minX = std::min(minX, s.position.x), maxX = std::max(maxX, s.position.x);
      minY = std::min(minY, s.position.y), maxY = std::max(maxY, s.position.y);
    }
    if (!(minX <= maxX)) return;  // no finite sample: an empty grid
    origin_ = {minX, minY};
    cell_ = radius;
    const double width = maxX - minX, height = maxY - minY;
    if (!std::isfinite(width) || !std::isfinite(height)) cell_ = INFINITY;  // one cell holds all
    const double budget = 4.0 * double(samples.size()) + 64;
    auto cells = [&] { return (std::floor(width / cell_) + 1) * (std::floor(height / cell_) + 1); };
    // At least 10% wider each round, so the loop ends within a few dozen rounds.
    while (cells() > budget) cell_ *= std::max(1.1, std::sqrt(cells() / budget));
    nx_ = std::isfinite(cell_) ? int(std::floor(width / cell_)) + 1 : 1;
    ny_ = std::isfinite(cell_) ? int(std::floor(height / cell_)) + 1 : 1;

    std::vector<int> cellOfSample(samples.size(), -1);
    cellStart_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!isFinite(samples[i].position)) continue;
      cellOfSample[i] = cellIndex(column(samples[i].position.x), row(samples[i].position.y));
      ++cellStart_[std::size_t(cellOfSample[i]) + 1];
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    members_.resize(std::size_t(cellStart_.back()));
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (cellOfSample[i] >= 0) members_[std::size_t(fill[std::size_t(cellOfSample[i])]++)] = int(i);
  }

  // Calls visit(j) for every sample in the cells around p (p finite).
  template <class F>
  void forNearby(Vec2 p, F&& visit) const {
    if (members_.empty()) return;
    const int cx = column(p.x), cy = row(p.y);
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
        const int c = cellIndex(x, y);
        for (int k = cellStart_[std::size_t(c)]; k < cellStart_[std::size_t(c) + 1]; ++k)
          visit(members_[std::size_t(k)]);
      }
  }

 private:
  // Clamped, so rounding at the far edge (or a NaN) cannot leave the grid.
  static int clampedCell(double q, int n) { return q >= 0 ? int(std::min(q, double(n - 1))) : 0; }
  int column(double x) const { return clampedCell(std::floor((x - origin_.x) / cell_), nx_); }
  int row(double y) const { return clampedCell(std::floor((y - origin_.y) / cell_), ny_); }
  int cellIndex(int x, int y) const { return y * nx_ + x; }

  Vec2 origin_;
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cellStart_, members_;
};

using RowEntries = std::vector<std::pair<int, double>>;  // (column, weight)

// Row i of W: every other finite sample within radius whose symmetric weight
// reaches 1e-12, in ascending column order.
RowEntries affinityRow(const std::vector<StrokeSample>& samples, int i, const SampleGrid& grid,
                       const AffinityParameters& params) {
  RowEntries row;
  const Vec2 p = samples[std::size_t(i)].position;
  if (!isFinite(p)) return row;
  const double radius2 = params.radius * params.radius;
  grid.forNearby(p, [&](int j) {
    if (j == i) return;
    const Vec2 d = samples[std::size_t(j)].position - p;
    if (d.x * d.x + d.y * d.y > radius2) return;
    const double w = symmetricWeight(samples[std::size_t(i)], samples[std::size_t(j)], params);
    if (w >= 1e-12) row.emplace_back(j, w);
  });
  std::sort(row.begin(), row.end());
  return row;
}

}  // namespace

// Rows are computed independently (each by one iteration) and joined by a
// prefix sum afterwards, so W does not depend on the thread count.
SparseAffinity affinityMatrix(const SampleSet& samples, const AffinityParameters& params) {
  validate(params);
  const std::vector<StrokeSample>& s = samples.samples;
  const SampleGrid grid(s, params.radius);
  std::vector<RowEntries> rows(s.size());
  detail::parallelFor(s.size(), 64, [&](std::size_t i) { rows[i] = affinityRow(s, int(i), grid, params); });

  SparseAffinity w;
  w.n = int(s.size());
  w.rowStart.assign(s.size() + 1, 0);
  for (std::size_t i = 0; i < s.size(); ++i) w.rowStart[i + 1] = w.rowStart[i] + int(rows[i].size());
  w.column.reserve(std::size_t(w.rowStart.back()));
  w.weight.reserve(std::size_t(w.rowStart.back()));
  for (const RowEntries& row : rows)
    for (const auto& [j, value] : row) {
      w.column.push_back(j);
      w.weight.push_back(value);
    }
  return w;
}

}  // namespace photic
