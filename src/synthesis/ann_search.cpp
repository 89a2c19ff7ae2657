#include "ann_search.h"

#include <Eigen/Dense>
#include <nanoflann.hpp>

#include <algorithm>

namespace photic::synthesis_detail {

void Pca::project(const float* in, float* out) const {
  for (int r = 0; r < outputDims; ++r) {
    const float* b = &basis[std::size_t(r) * std::size_t(inputDims)];
    float s = 0;
    for (int c = 0; c < inputDims; ++c) s += b[c] * (in[c] - mean[std::size_t(c)]);
    out[r] = s;
  }
}

Pca fitPca(const std::vector<float>& rows, int dims, int keep) {
  Pca p;
  p.inputDims = dims;
  const std::size_t count = dims > 0 ? rows.size() / std::size_t(dims) : 0;
  p.mean.assign(std::size_t(dims), 0.0f);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dims);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < dims; ++c) mean(c) += rows[i * std::size_t(dims) + std::size_t(c)];
  if (count > 0) mean /= double(count);
  for (int c = 0; c < dims; ++c) p.mean[std::size_t(c)] = float(mean(c));
  const int out = keep <= 0 || keep >= dims ? dims : keep;
  p.outputDims = out;
  if (out == dims) {
    // No reduction: the identity, so the search sees the features as they are.
    p.basis.assign(std::size_t(dims) * std::size_t(dims), 0.0f);
    for (int c = 0; c < dims; ++c) p.basis[std::size_t(c) * std::size_t(dims) + std::size_t(c)] = 1;
    return p;
  }
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(dims, dims);
  Eigen::VectorXd x(dims);
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < dims; ++c) x(c) = rows[i * std::size_t(dims) + std::size_t(c)] - mean(c);
    cov.selfadjointView<Eigen::Lower>().rankUpdate(x);
  }
  cov = cov.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  // Eigenvalues ascend: the last `out` vectors are the leading ones. A sign
  // convention (largest entry positive) keeps the basis the same run to run.
  p.basis.resize(std::size_t(out) * std::size_t(dims));
  for (int r = 0; r < out; ++r) {
    Eigen::VectorXd v = eig.eigenvectors().col(dims - 1 - r);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v(big) < 0) v = -v;
    for (int c = 0; c < dims; ++c) p.basis[std::size_t(r) * std::size_t(dims) + std::size_t(c)] = float(v(c));
  }
  return p;
}

namespace {

struct PointCloud {
  const std::vector<float>* points;
  int dims;
  std::size_t kdtree_get_point_count() const { return points->size() / std::size_t(dims); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i * std::size_t(dims) + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloud>, PointCloud, -1,
                                                 std::uint32_t>;

}  // namespace

struct FeatureIndex::Tree {
  PointCloud cloud;
  synthesis_detail::Tree tree;
  Tree(const std::vector<float>* points, int dims)
      : cloud{points, dims}, tree(dims, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

FeatureIndex::FeatureIndex(std::vector<float> points, int dims) : points_(std::move(points)), dims_(dims) {
  tree_ = std::make_unique<Tree>(&points_, dims_);  // nanoflann builds the tree in its constructor
}

FeatureIndex::~FeatureIndex() = default;

int FeatureIndex::nearest(const float* query, int k, float eps, std::int32_t* indices) const {
  const std::size_t count = points_.size() / std::size_t(dims_);
  const std::size_t want = std::min<std::size_t>(std::size_t(k), count);
  if (want == 0) return 0;
  std::uint32_t found[32];
  float dist[32];
  nanoflann::KNNResultSet<float, std::uint32_t> result(want);
  result.init(found, dist);
  tree_->tree.findNeighbors(result, query, nanoflann::SearchParams(32, eps));
  const int n = int(result.size());
  for (int i = 0; i < n; ++i) indices[i] = std::int32_t(found[i]);
  return n;
}

}  // namespace photic::synthesis_detail
