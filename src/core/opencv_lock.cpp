#include "opencv_lock.h"

namespace photic::detail {

std::mutex& openCvMutex() {
  static std::mutex m;
  return m;
}

}  // namespace photic::detail
