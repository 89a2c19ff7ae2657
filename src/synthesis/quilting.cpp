// imageQuilting (quilting.h): Efros & Freeman's texture transfer, the
// patch-based baseline of SPEC §6. B′ is filled in raster order with blocks
// of A′; a block's error is a mean squared difference per sample, so that
// alpha means the same at every block size and channel count.
#include "photic/synthesis/quilting.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "../core/number_text.h"
#include "../core/parallel.h"
#include "hash.h"
#include "photic/core/error.h"

namespace photic {

namespace {

using detail::numberText;
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void refuse(const std::string& what) { throw ParameterError("image quilting: " + what); }

void checkParameters(const QuiltingParameters& p) {
  if (p.patch < 4) refuse("patch must be at least 4 (got " + std::to_string(p.patch) + ")");
  if (p.overlap < 0 || 2 * p.overlap >= p.patch)
    refuse("overlap must be 0 (patch / 6) or in [1, patch / 2) = [1, " + numberText(p.patch / 2.0) + ") (got " +
           std::to_string(p.overlap) + ")");
  if (!std::isfinite(p.alpha) || p.alpha < 0 || p.alpha > 1)
    refuse("alpha must be in [0, 1] (got " + numberText(p.alpha) + ")");
  if (p.iterations < 1 || p.iterations > 5)
    refuse("iterations must be in [1, 5] (got " + std::to_string(p.iterations) + ")");
  if (!std::isfinite(p.tolerance) || p.tolerance < 0)
    refuse("tolerance must be a number >= 0 (got " + numberText(p.tolerance) + ")");
}

std::string sizeText(const FloatImage& im) { return std::to_string(im.width) + "x" + std::to_string(im.height); }

void checkImage(const FloatImage& im, const char* name) {
  const std::string n(name);
  if (im.width < 1 || im.height < 1) refuse(n + " is empty (" + sizeText(im) + ")");
  if (im.channels != 1 && im.channels != 3)
    refuse(n + " has " + std::to_string(im.channels) + " channels (expected 1 or 3)");
  if (im.data.size() != std::size_t(im.width) * std::size_t(im.height) * std::size_t(im.channels))
    refuse(n + " holds " + std::to_string(im.data.size()) + " samples for " + sizeText(im) + "x" +
           std::to_string(im.channels));
}

// One pass of the schedule (quilting.h): block side, overlap, the weight of
// the correspondence error, and whether a previous B′ is matched.
struct Pass {
  int patch, overlap;
  double alpha;
  bool previous;
};

std::vector<Pass> schedule(const QuiltingParameters& p) {
  const int overlap0 = p.overlap > 0 ? p.overlap : std::max(1, p.patch / 6);
  std::vector<Pass> passes;
  for (int i = 0; i < p.iterations; ++i) {
    // Efros & Freeman §3 shrink the block by a third at each pass:
    // side·(2/3)^i, never below the smallest block the parameters allow.
    const double scale = std::pow(2.0 / 3.0, i);
    const int patch = std::max(4, int(std::lround(p.patch * scale)));
    const int overlap = std::clamp(int(std::lround(overlap0 * scale)), 1, (patch - 1) / 2);
    const double alpha = p.iterations == 1 ? p.alpha : 1 - (0.8 * i / (p.iterations - 1) + 0.1);
    passes.push_back({patch, overlap, alpha, i > 0});
  }
  return passes;
}

// Σ (a_i − b_i)² over n floats, in eight lanes so the compiler vectorises it
// without reassociating (the order is fixed: the same sum on every thread).
inline float ssd(const float* a, const float* b, int n) {
  float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int i = 0;
  for (; i + 8 <= n; i += 8)
    for (int k = 0; k < 8; ++k) {
      const float d = a[i + k] - b[i + k];
      acc[k] += d * d;
    }
  float tail = 0;
  for (; i < n; ++i) {
    const float d = a[i] - b[i];
    tail += d * d;
  }
  return ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + tail;
}

// A block of B′: its top-left corner, its size (clipped at B′'s right and
// bottom edges) and which neighbours it overlaps.
struct Block {
  int x, y, w, h;
  bool left, top;
};

// Summed-area table of one channel (double, (w + 1) × (h + 1)): the sum of
// any rectangle in four reads.
class AreaSums {
 public:
  AreaSums(const FloatImage& im, int channel) : stride_(std::size_t(im.width) + 1), s_(stride_ * (im.height + 1), 0) {
    for (int y = 0; y < im.height; ++y) {
      double row = 0;
      for (int x = 0; x < im.width; ++x) {
        row += im.at(x, y, channel);
        s_[(y + 1) * stride_ + std::size_t(x) + 1] = s_[y * stride_ + std::size_t(x) + 1] + row;
      }
    }
  }
  double sum(int x, int y, int w, int h) const {
    const std::size_t x0 = std::size_t(x), y0 = std::size_t(y), x1 = x0 + std::size_t(w), y1 = y0 + std::size_t(h);
    return s_[y1 * stride_ + x1] - s_[y0 * stride_ + x1] - s_[y1 * stride_ + x0] + s_[y0 * stride_ + x0];
  }
  const double* row(int y) const { return &s_[std::size_t(y) * stride_]; }
  const double* data() const { return s_.data(); }
  std::size_t stride() const { return stride_; }

 private:
  std::size_t stride_;
  std::vector<double> s_;
};

// The images one pass reads: luminance of A and B, A′, the B′ being made and
// the previous pass's B′ (or none); sums[0] of A's luminance, sums[1 + k] of
// A′'s channel k.
struct Images {
  const FloatImage &lumA, &aPrime, &lumB;
  FloatImage& out;
  const FloatImage* previous;
  const std::vector<AreaSums>& sums;
};

// Σ over a rectangle of channel k of an image, directly (a B′ block's
// regions, once per block).
double regionSum(const FloatImage& im, int k, int x, int y, int w, int h) {
  double s = 0;
  for (int v = y; v < y + h; ++v)
    for (int u = x; u < x + w; ++u) s += im.at(u, v, k);
  return s;
}

// The error of A′'s block at (cx, cy) for one B′ block: correspondence rows
// (luminance) plus the overlap rows (the top overlap's full rows, then the
// left overlap's first columns) and the previous B′. Summed a row at a time;
// once the sum passes `limit` the candidate cannot be picked and +∞ is
// returned (adding non-negative terms never lowers a float sum, so the
// rejection is exact, not a heuristic). Before any row, lower bounds from
// region sums alone — Σ_R (p − q)² ≥ (Σ_R p − Σ_R q)² / |R| (Cauchy–
// Schwarz), summed over a partition of the block — reject the many
// candidates whose tone is far off: first with the whole regions (a few
// table reads), then with each region cut into a kGrid × kGrid (strips: 1 ×
// kGrid) partition, a tighter bound.
class BlockError {
 public:
  BlockError(const Images& im, const Block& b, int overlap, double alpha) : im_(im), b_(b) {
    oh_ = b.top ? std::min(overlap, b.h) : 0;
    ow_ = b.left ? std::min(overlap, b.w) : 0;
    const double overlapSamples = double(oh_) * b.w + double(ow_) * (b.h - oh_);
    const double textureSamples =
        im.aPrime.channels * (overlapSamples + (im.previous ? double(b.w) * b.h : 0.0));
    wCorr_ = alpha / (double(b.w) * b.h);
    wTex_ = textureSamples > 0 ? (1 - alpha) / textureSamples : 0;
    for (int level = 0; level < 2; ++level) {
      const int g = level == 0 ? 1 : kGrid;
      addRegions(level, 0, im.lumB, 0, 0, 0, b.w, b.h, g, g, wCorr_);
      if (wTex_ > 0)
        for (int k = 0; k < im.aPrime.channels; ++k) {
          addRegions(level, 1 + k, im.out, k, 0, 0, b.w, oh_, g, 1, wTex_);
          addRegions(level, 1 + k, im.out, k, 0, oh_, ow_, b.h - oh_, 1, g, wTex_);
          if (im.previous) addRegions(level, 1 + k, *im.previous, k, 0, 0, b.w, b.h, g, g, wTex_);
        }
    }
  }

  // The whole-region bound of every candidate of row cy, cx = 0 … n − 1, at
  // once: contiguous reads of the tables' rows, so the loop vectorises.
  void coarseBounds(int cy, int n, double* out) const {
    std::fill(out, out + n, 0.0);
    for (const Region& r : regions_[0]) {
      const AreaSums& t = im_.sums[std::size_t(r.table)];
      const double *top = t.row(cy + r.dy) + r.dx, *bottom = t.row(cy + r.dy + r.h) + r.dx;
      for (int cx = 0; cx < n; ++cx) {
        const double d = (bottom[cx + r.w] - top[cx + r.w]) - (bottom[cx] - top[cx]) - r.target;
        out[cx] += r.weight * d * d;
      }
    }
  }

  // Whether a lower bound proves the error above limit. The bound is in
  // double from table differences, the error in float sums: the margins
  // (relative, and absolute for a limit of 0, when B = A) keep rounding from
  // ever rejecting a candidate the exact error keeps.
  static bool rejects(double bound, double limit) {
    constexpr double kBoundMargin = 1 - 1e-4, kBoundSlack = 1e-12;
    return bound * kBoundMargin - kBoundSlack > limit;
  }

  // The error (or +∞ once above limit) given the candidate's coarse bound.
  double operator()(int cx, int cy, double limit, double coarse) const {
    if (limit < kInf && (rejects(coarse, limit) || finerBoundRejects(cx, cy, limit))) return kInf;
    const int c = im_.aPrime.channels;
    double err = 0;
    for (int v = 0; v < b_.h; ++v) {
      const float* ar = &im_.lumA.data[im_.lumA.index(cx, cy + v)];
      const float* br = &im_.lumB.data[im_.lumB.index(b_.x, b_.y + v)];
      double row = wCorr_ * ssd(ar, br, b_.w);
      if (wTex_ > 0) {
        const float* pr = &im_.aPrime.data[im_.aPrime.index(cx, cy + v)];
        const std::size_t at = im_.out.index(b_.x, b_.y + v);
        float t = 0;
        if (v < oh_) t += ssd(pr, &im_.out.data[at], b_.w * c);
        else if (ow_ > 0) t += ssd(pr, &im_.out.data[at], ow_ * c);
        if (im_.previous) t += ssd(pr, &im_.previous->data[at], b_.w * c);
        row += wTex_ * t;
      }
      err += row;
      if (err > limit) return kInf;
    }
    return err;
  }

  int overlapRows() const { return oh_; }
  int overlapColumns() const { return ow_; }

 private:
  static constexpr int kGrid = 4;

  // A rectangle of the block (offset from its corner) in table `table` of
  // im_.sums, the sum of the target there, and weight / area.
  // corner[]: the offsets of its table corners (top-left, top-right,
  // bottom-left, bottom-right) from the candidate's top-left corner; every
  // table has A's size, so one set of offsets serves them all.
  struct Region {
    int table, dx, dy, w, h;
    double target, weight;
    std::ptrdiff_t corner[4];
  };

  // The rectangle (dx, dy, w, h) of the block cut into gx × gy cells, each
  // compared with channel k of `target`.
  void addRegions(int level, int table, const FloatImage& target, int k, int dx, int dy, int w, int h, int gx, int gy,
                  double weight) {
    for (int j = 0; j < gy; ++j)
      for (int i = 0; i < gx; ++i) {
        const int x0 = dx + i * w / gx, x1 = dx + (i + 1) * w / gx, y0 = dy + j * h / gy, y1 = dy + (j + 1) * h / gy;
        if (x1 <= x0 || y1 <= y0) continue;
        const double sum = regionSum(target, k, b_.x + x0, b_.y + y0, x1 - x0, y1 - y0);
        const auto stride = std::ptrdiff_t(im_.sums[0].stride());
        const std::ptrdiff_t top = y0 * stride, bottom = y1 * stride;
        regions_[std::size_t(level)].push_back({table, x0, y0, x1 - x0, y1 - y0, sum,
                                                weight / ((x1 - x0) * (y1 - y0)),
                                                {top + x0, top + x1, bottom + x0, bottom + x1}});
      }
  }

  // Whether the partition's bound rejects the candidate; stops as soon as
  // the partial bound does (its terms are non-negative).
  bool finerBoundRejects(int cx, int cy, double limit) const {
    const std::ptrdiff_t base = std::ptrdiff_t(cy) * std::ptrdiff_t(im_.sums[0].stride()) + cx;
    double lb = 0;
    for (const Region& r : regions_[1]) {
      const double* t = im_.sums[std::size_t(r.table)].data() + base;
      const double d = (t[r.corner[3]] - t[r.corner[1]]) - (t[r.corner[2]] - t[r.corner[0]]) - r.target;
      lb += r.weight * d * d;
      if (rejects(lb, limit)) return true;
    }
    return false;
  }

  const Images& im_;
  Block b_;
  int oh_ = 0, ow_ = 0;
  double wCorr_ = 0, wTex_ = 0;
  std::vector<Region> regions_[2];
};

struct Position {
  int x = -1, y = -1;
};

// The block of A′ for block b: every position of A′ where b fits (stride 1)
// is scored in parallel, one candidate row per task; the pick is random among
// those within (1 + tolerance) of the best, by the hash of (seed, pass,
// block). The rejection bound starts from the best of `hints` (the
// continuations of the left and top neighbours' sources) and of a first scan
// of every 4th position in x and y: that minimum is exact whatever the
// threads did, so every thread starts from the same bound (BlockError then
// rejects about 94 % of the candidates by their bounds alone).
Position chooseBlock(const Images& im, const Block& b, const BlockError& error, double tolerance,
                     std::uint64_t seed, int pass, int blockIndex, const std::vector<Position>& hints,
                     std::vector<double>& errors) {
  const int ncx = im.lumA.width - b.w + 1, ncy = im.lumA.height - b.h + 1;
  const std::size_t n = std::size_t(ncx) * std::size_t(ncy);
  const double slack = 1 + tolerance;
  double bound = kInf;
  for (const Position& q : hints)
    if (q.x >= 0 && q.y >= 0 && q.x < ncx && q.y < ncy) bound = std::min(bound, error(q.x, q.y, kInf, 0) * slack);
  errors.resize(n);
  // Each scan fills the rows it visits and returns the best error of each.
  std::vector<double> rowBest(static_cast<std::size_t>(ncy));
  const auto scan = [&](int stride) {
    const std::size_t rows = std::size_t((ncy + stride - 1) / stride);
    detail::parallelFor(rows, 1, [&](std::size_t r) {
      const int cy = int(r) * stride;
      double limit = bound, best = kInf;
      double* e = errors.data() + std::size_t(cy) * std::size_t(ncx);
      // The row's coarse bounds go where its errors will be, then are replaced.
      error.coarseBounds(cy, ncx, e);
      for (int cx = 0; cx < ncx; cx += stride) {
        e[cx] = error(cx, cy, limit, e[cx]);
        if (e[cx] < kInf) {
          best = std::min(best, e[cx]);
          limit = std::min(limit, e[cx] * slack);
        }
      }
      rowBest[r] = best;
    });
    return *std::min_element(rowBest.begin(), rowBest.begin() + std::ptrdiff_t(rows));
  };
  constexpr int kCoarseStride = 4;
  bound = std::min(bound, scan(kCoarseStride) * slack);
  const double within = scan(1) * slack;

  // The pick: the k-th candidate within tolerance in raster order, found
  // through per-row counts (rows counted in parallel, each by one task).
  std::vector<std::size_t> count(static_cast<std::size_t>(ncy));
  detail::parallelFor(std::size_t(ncy), 8, [&](std::size_t r) {
    const double* e = errors.data() + r * std::size_t(ncx);
    std::size_t c = 0;
    for (int cx = 0; cx < ncx; ++cx) c += e[cx] <= within ? 1 : 0;
    count[r] = c;
  });
  std::size_t total = 0;
  for (std::size_t c : count) total += c;
  std::size_t k = synthesis_detail::pickIndex(synthesis_detail::hashOf(seed, pass, blockIndex), total);
  for (std::size_t r = 0; r < count.size(); ++r) {
    if (k >= count[r]) {
      k -= count[r];
      continue;
    }
    const double* e = errors.data() + r * std::size_t(ncx);
    for (int cx = 0; cx < ncx; ++cx)
      if (e[cx] <= within && k-- == 0) return {cx, int(r)};
  }
  return {0, 0};  // not reached: the best candidate is always within
}

// The minimum-error path down a rows × cols cost grid (dynamic programming,
// 8-connected steps): the column of the path in every row. Ties go to the
// lower column, so the path is the same on every run.
std::vector<int> cheapestPath(const std::vector<float>& cost, int rows, int cols) {
  std::vector<float> acc(cost);
  for (int r = 1; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      float m = acc[std::size_t((r - 1) * cols + c)];
      if (c > 0) m = std::min(m, acc[std::size_t((r - 1) * cols + c - 1)]);
      if (c + 1 < cols) m = std::min(m, acc[std::size_t((r - 1) * cols + c + 1)]);
      acc[std::size_t(r * cols + c)] += m;
    }
  std::vector<int> path(static_cast<std::size_t>(rows));
  const float* last = &acc[std::size_t((rows - 1) * cols)];
  path.back() = int(std::min_element(last, last + cols) - last);
  for (int r = rows - 2; r >= 0; --r) {
    const int c0 = path[std::size_t(r + 1)];
    int bestC = c0;
    for (int c = std::max(0, c0 - 1); c <= std::min(cols - 1, c0 + 1); ++c)
      if (acc[std::size_t(r * cols + c)] < acc[std::size_t(r * cols + bestC)] ||
          (acc[std::size_t(r * cols + c)] == acc[std::size_t(r * cols + bestC)] && c < bestC))
        bestC = c;
    path[std::size_t(r)] = bestC;
  }
  return path;
}

// Copies A′'s block at src into B′ behind the minimum-error boundary cuts
// through the left and top overlaps: on the far side of a cut B′ keeps what
// its neighbour put there (Efros & Freeman §2.1).
void placeBlock(const Images& im, const Block& b, Position src, int ow, int oh) {
  const int c = im.aPrime.channels;
  const auto diff = [&](int u, int v) {
    float s = 0;
    for (int k = 0; k < c; ++k) {
      const float d = im.aPrime.at(src.x + u, src.y + v, k) - im.out.at(b.x + u, b.y + v, k);
      s += d * d;
    }
    return s;
  };
  std::vector<unsigned char> take(std::size_t(b.w) * std::size_t(b.h), 1);
  if (ow > 0) {  // vertical cut: one column per row
    std::vector<float> cost(std::size_t(b.h) * std::size_t(ow));
    for (int v = 0; v < b.h; ++v)
      for (int u = 0; u < ow; ++u) cost[std::size_t(v * ow + u)] = diff(u, v);
    const std::vector<int> cut = cheapestPath(cost, b.h, ow);
    for (int v = 0; v < b.h; ++v)
      for (int u = 0; u < cut[std::size_t(v)]; ++u) take[std::size_t(v * b.w + u)] = 0;
  }
  if (oh > 0) {  // horizontal cut: one row per column (the grid transposed)
    std::vector<float> cost(std::size_t(b.w) * std::size_t(oh));
    for (int u = 0; u < b.w; ++u)
      for (int v = 0; v < oh; ++v) cost[std::size_t(u * oh + v)] = diff(u, v);
    const std::vector<int> cut = cheapestPath(cost, b.w, oh);
    for (int u = 0; u < b.w; ++u)
      for (int v = 0; v < cut[std::size_t(u)]; ++v) take[std::size_t(v * b.w + u)] = 0;
  }
  for (int v = 0; v < b.h; ++v)
    for (int u = 0; u < b.w; ++u)
      if (take[std::size_t(v * b.w + u)])
        for (int k = 0; k < c; ++k) im.out.at(b.x + u, b.y + v, k) = im.aPrime.at(src.x + u, src.y + v, k);
}

// Blocks along one side of B′: patch-wide steps of patch − overlap until the
// side is covered (the last block clipped).
int blockCount(int side, int patch, int overlap) {
  if (side <= patch) return 1;
  const int step = patch - overlap;
  return (side - patch + step - 1) / step + 1;
}

}  // namespace

FloatImage imageQuilting(const FloatImage& a, const FloatImage& aPrime, const FloatImage& b,
                         const QuiltingParameters& p) {
  checkParameters(p);
  checkImage(a, "a");
  checkImage(aPrime, "aPrime");
  checkImage(b, "b");
  if (a.width != aPrime.width || a.height != aPrime.height)
    refuse("a is " + sizeText(a) + " but aPrime is " + sizeText(aPrime) + " (they must be the same size)");
  if (aPrime.width < p.patch || aPrime.height < p.patch)
    refuse("aPrime is " + sizeText(aPrime) + ", smaller than patch " + std::to_string(p.patch));

  const FloatImage lumA = luminanceOf(a), lumB = luminanceOf(b);
  std::vector<AreaSums> sums;
  sums.emplace_back(lumA, 0);
  for (int k = 0; k < aPrime.channels; ++k) sums.emplace_back(aPrime, k);
  FloatImage previous;
  std::vector<double> errors;
  const std::vector<Pass> passes = schedule(p);
  for (std::size_t pi = 0; pi < passes.size(); ++pi) {
    const Pass& pass = passes[pi];
    FloatImage out(b.width, b.height, aPrime.channels);
    const Images im{lumA, aPrime, lumB, out, pass.previous ? &previous : nullptr, sums};
    const int step = pass.patch - pass.overlap;
    const int nx = blockCount(b.width, pass.patch, pass.overlap);
    const int ny = blockCount(b.height, pass.patch, pass.overlap);
    std::vector<Position> sources(std::size_t(nx) * std::size_t(ny));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int x = i * step, y = j * step;
        const Block blk{x, y, std::min(pass.patch, b.width - x), std::min(pass.patch, b.height - y), i > 0, j > 0};
        const BlockError error(im, blk, pass.overlap, pass.alpha);
        // A′ continued from the neighbours' sources matches their overlaps
        // exactly where it fits: a good first bound for the search.
        std::vector<Position> hints;
        if (i > 0) {
          const Position l = sources[std::size_t(j * nx + i - 1)];
          hints.push_back({l.x + step, l.y});
        }
        if (j > 0) {
          const Position t = sources[std::size_t((j - 1) * nx + i)];
          hints.push_back({t.x, t.y + step});
        }
        const int index = j * nx + i;
        const Position src = chooseBlock(im, blk, error, p.tolerance, p.seed, int(pi), index, hints, errors);
        sources[std::size_t(index)] = src;
        placeBlock(im, blk, src, error.overlapColumns(), error.overlapRows());
      }
    previous = std::move(out);
  }
  return previous;
}

}  // namespace photic
