// Process-wide allocator settings for the shells (photic-render, photic-bench).
//
// On the machines Photic is built and measured on, the first touch of a fresh
// page costs ~2.6 ms per MiB (measured: 512 MiB memset of new memory takes
// 1.3 s), which made page faults half of the precompute time of a 1.1M-face
// mesh. glibc hands every block above its mmap threshold straight back to the
// kernel on free, so the next stage's arrays are faulted in again. Raising the
// threshold to its maximum (32 MiB) and keeping freed memory in the process lets
// one stage reuse what the previous stage freed.
#pragma once

namespace photic {

// Call once at the start of main(). Harmless where it is not needed.
void tuneAllocatorForLargeArrays();

}  // namespace photic
