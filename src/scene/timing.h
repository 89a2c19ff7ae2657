// Internal to scene/: the wall time of one step, in milliseconds (the
// stage timings of RenderResult).
#pragma once
#include <chrono>

namespace photic::detail {

template <class F>
double timedMs(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace photic::detail
