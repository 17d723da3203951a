// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Memory_h
#define densecorr_Memory_h

namespace densecorr
{

/// For a program that maps large meshes, called once at its start: from
/// then on the C library keeps the memory that the program frees for its
/// next allocations instead of handing it back to the system. Each stage
/// allocates and frees arrays of hundreds of megabytes on a million-vertex
/// mesh, and memory the system hands out anew is zeroed page by page on
/// first touch: on a 1M-vertex pair that cost the cut, the cage and the
/// extraction 6 of their 14 s. The process's footprint then stays at its
/// peak until it exits, which is why a library does not call it for its
/// host; the densecorr command and the benchmarks do. Returns whether the C
/// library took the setting (glibc does; elsewhere it does nothing).
bool keepFreedMemoryForReuse();

} // namespace densecorr

#endif
