// Internal: what LineWorkspace holds for the zero-set line types that run
// every frame (smooth contours, suggestive contours and highlights).
#pragma once
#include <cstdint>
#include <vector>

#include "photic/lines/LineSet.h"
#include "photic/lines/trace.h"
#include "photic/lines/workspace.h"

namespace photic {

struct LineWorkspace::Buffers {
  // Per vertex. Contours: n·v and the sign of κ_r; suggestive contours: the
  // zero-set field, the test's numerator and n·v (suggestive.cpp).
  std::vector<double> ndotv, radial, zero, test;
  std::vector<std::uint8_t> code;  // detail::signCode of the field traced
  EdgeCrossings crossings;
  TraceWorkspace trace;
  // One chain at a time while it is cut to a test.
  std::vector<LineVertex> vertices;
  std::vector<int> entries;
};

namespace detail {
// The workspace's buffers, or a fresh set in `local` when there is none.
inline LineWorkspace::Buffers& zeroSetBuffers(LineWorkspace* workspace, LineWorkspace& local) {
  return (workspace ? *workspace : local).buffers.get();
}
}  // namespace detail

}  // namespace photic
