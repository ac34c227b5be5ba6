// Giving back the resident pages of read-only data mapped from a file.
//
// Why: a render executable carries its clock-independent scene as bytes in
// its own read-only data (200 MB for 10^6 spheres). Decoding them faults
// every page in, and the pages stay counted against the process beside the
// objects decoded from them: the 10^6-sphere field peaked at 556 MB, the
// bytes a third of it. Pages of a file's private, unwritten mapping can be
// dropped at any time (the kernel reads them back from the file if they are
// touched again), so the decoder gives back what it has read as it goes.
#pragma once

#include <cstddef>

namespace imagin {

// Whether [begin, begin + size) lies in one read-only, private mapping of a
// file (checked in /proc/self/maps): only such pages may be dropped without
// losing their contents.
bool isReadOnlyFileMapping(const void *begin, size_t size);

// Drops the whole pages inside [begin, begin + size) from the process's
// resident memory (madvise MADV_DONTNEED). The caller has checked
// isReadOnlyFileMapping for a range around it: the contents stay as they
// were, read back from the file when touched. A no-op where unsupported.
void dropFilePages(const void *begin, size_t size);

} // namespace imagin
