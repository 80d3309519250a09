// The process's heap policy for frame loops. glibc gives memory back to the kernel when the free space at the top
// of its heap exceeds a trim threshold, and serves large blocks with mmap; both thresholds adapt to the block sizes it
// sees (starting at 128 KB). A camera loop allocates and frees a few dozen frame-sized (1.2 MB at 640x480 float)
// temporaries a frame (the depth-noise model's OpenCV expressions, the renderer's read-back), so the freed top of the
// heap keeps crossing the adapted threshold: it is trimmed, and the next frame faults the same pages back in, zeroed.
// On this kind of virtual machine a page fault is dear: furniture/two_chairs_swap seed 1 ran 45 s of wall time, 13.7 s
// of it in the kernel, against 17 s with 1.1 s in the kernel once freed memory is kept (the same metrics, byte for
// byte; measured 2026-12-18, README "Execution speed"). Keeping it costs at most the loop's peak heap, held to the end.
#pragma once

#include <malloc.h>

namespace testbed {

// Blocks up to 32 MB (glibc's largest mmap threshold) come from the heap, and freed heap is kept for reuse (up to
// 1 GB at its top) instead of being returned to the kernel each frame. Call once, first thing in main().
inline void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace testbed
