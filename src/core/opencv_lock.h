// Internal, shared by the stages that call OpenCV (photo, synthesis): the one
// lock every call into OpenCV holds, so our code calls it from one thread at
// a time: OpenCV core loads the system's libblas.so.3, and Debian's serial
// OpenBLAS is not safe with concurrent callers (docs/dependencies.md). No
// stage runs OpenCV inside a parallel loop of ours; OpenCV's own parallel
// loops (TBB, shared with ours and bounded by tbb::global_control) run inside
// a call and give the same pixels for any thread count (docs/photo.md). It
// lives in core, whose private headers every stage may share, and needs no
// OpenCV header itself.
#pragma once
#include <mutex>

namespace photic::detail {

std::mutex& openCvMutex();

}  // namespace photic::detail
