// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Parallel_h
#define densecorr_Parallel_h

#include <functional>

namespace densecorr
{

/// Runs task(i) for every i in [0, count) on up to `threads` threads (0: as
/// many as the hardware has), for work split into independent pieces such as
/// the parts of a mesh. `finished(done)` is called on the calling thread each
/// time a task ends, with the number ended so far, so that it may report
/// progress where only the calling thread may.
///
/// While more than one task runs at once, OpenBLAS (which CHOLMOD's
/// supernodal factorisations call) and OpenMP regions (which CHOLMOD's loops
/// open) run single-threaded: their own threads would compete with ours for
/// the same cores and make both slower.
///
/// Once every task has ended, rethrows the exception of the lowest index
/// that threw, if any.
void parallelFor(int count, const std::function<void(int)>& task,
  const std::function<void(int)>& finished = {}, int threads = 0);

} // namespace densecorr

#endif
