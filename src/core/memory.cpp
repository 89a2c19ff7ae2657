#include "photic/core/memory.h"

#include <malloc.h>

namespace photic {

void tuneAllocatorForLargeArrays() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum on 64-bit
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // keep up to 1 GiB of freed heap for reuse
}

}  // namespace photic
