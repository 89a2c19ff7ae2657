// Internal to src/synthesis: the approximate nearest-neighbour search of
// image analogies (analogy.h, SPEC §6): a PCA of the neighbourhood features
// and a nanoflann kd-tree over the reduced ones, as Hertzmann et al. reduce
// their features before an ANN search.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

namespace photic::synthesis_detail {

// x ↦ Bᵀ(x − mean), B the `keep` leading eigenvectors of the rows'
// covariance (all dimensions when keep is 0 or >= dims).
struct Pca {
  int inputDims = 0, outputDims = 0;
  std::vector<float> mean;   // inputDims
  std::vector<float> basis;  // outputDims rows of inputDims
  void project(const float* in, float* out) const;
};
// From `rows` (count × dims, row-major), e.g. a sample of the features.
Pca fitPca(const std::vector<float>& rows, int dims, int keep);

// A kd-tree over points (count × dims, row-major); queries are const and may
// run on many threads at once.
class FeatureIndex {
 public:
  FeatureIndex(std::vector<float> points, int dims);
  ~FeatureIndex();
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;
  // The k nearest points' indices (fewer when there are fewer points), best
  // first, as a (1 + eps)-approximate search. Returns how many were found.
  int nearest(const float* query, int k, float eps, std::int32_t* indices) const;
  int dims() const { return dims_; }

 private:
  struct Tree;
  std::vector<float> points_;
  int dims_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace photic::synthesis_detail
