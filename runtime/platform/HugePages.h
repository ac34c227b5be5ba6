// Transparent huge pages for the heap, where the kernel gives them only on
// request (THP mode "madvise").
//
// Why: a scene of 10^5–10^6 objects touches hundreds of megabytes of fresh
// heap while it is built (objects, shapes, BVH). With 4 KiB pages every first
// touch is a page fault, and in a virtual machine a fault is expensive: on the
// benchmark machine the faults were two thirds of building 10^5 spheres
// (imaginc --jit bench/scenes/spheres_1e5.img at 1x1: 4.25 s, 1.59 s with
// huge pages). With 2 MiB pages there is one fault per 512 of them.
//
// How: glibc's malloc serves every allocation from its brk heap (no mmap'd
// chunks), a large stretch of that heap (1 GiB) is reserved once (address space only:
// nothing is resident until touched) and advised MADV_HUGEPAGE, and the
// reservation is kept rather than trimmed. Pages still become resident only
// when touched, 2 MiB at a time. Memory the process frees stays in its heap
// for reuse instead of returning to the system.
//
// Off with IMAGIN_HUGEPAGES=0, and a no-op where THP is "always" (the kernel
// already does it), "never", absent, or the C library is not glibc.
#pragma once

namespace imagin {

// Call once, first thing in main(), before any large allocation. Returns
// whether the heap was set up for huge pages.
bool preferHugePages();

} // namespace imagin
