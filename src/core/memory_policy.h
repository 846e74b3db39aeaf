// The process's allocator policy for long runs: a fixed glibc mmap threshold, so that the
// resident size stays flat over tens of thousands of control frames (docs/HARDENING.md).
#pragma once

namespace smart {

// glibc raises its mmap threshold each time a mapped block is freed; from then on blocks of that
// size come from the heap and their pages stay resident. On the soak that was a one-off step of
// 1-2 MB some thousand frames in (occlusion, outdoor). Fixed at 1 MB: larger blocks are mapped
// and given back when freed; the per-frame ones (an image is 230 KB) stay on the heap, reused.
// Call once at the start of main(), before the first large allocation.
void useFixedMmapThreshold();

}  // namespace smart
