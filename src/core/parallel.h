// Internal: the one parallel loop shape every array pass uses. Each index is
// written by exactly one iteration, so results never depend on thread count.
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace photic::detail {

template <class F>
void parallelFor(std::size_t n, std::size_t grain, F&& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) body(i);
  });
}

}  // namespace photic::detail
