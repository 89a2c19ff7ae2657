// Internal: the one lock every call into OpenCV holds, whichever stage makes
// it (photo's filters and Canny, synthesis's feature points). Kept in core so
// that every stage that calls OpenCV shares it without including another
// stage's private header (docs/architecture.md).
#pragma once
#include <mutex>

namespace photic::detail {

// Held around every call into OpenCV, so our code calls it from one thread
// at a time: OpenCV core loads the system's libblas.so.3, and Debian's serial
// OpenBLAS is not safe with concurrent callers (docs/dependencies.md). No
// stage runs OpenCV inside a parallel loop; OpenCV's own parallel loops
// (TBB, shared with ours and bounded by tbb::global_control) run inside a
// call and give the same pixels for any thread count (docs/photo.md).
std::mutex& openCvMutex();

}  // namespace photic::detail
