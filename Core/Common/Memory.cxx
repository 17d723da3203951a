// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Memory.h"

#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace densecorr
{

bool keepFreedMemoryForReuse()
{
#if defined(__GLIBC__)
  // Without mmap, every allocation of the main arena comes from the heap,
  // whose freed space is reused; without trimming, the heap never shrinks.
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, -1) == 1;
#else
  return false;
#endif
}

} // namespace densecorr
