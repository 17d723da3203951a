// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Parallel_h
#define densecorr_Parallel_h

#include <atomic>
#include <functional>
#include <vector>

/// Progress and cancelling (for every Core algorithm that takes a progress
/// callback in its options, `std::function<void(double)> progress`):
/// - it is called on the calling thread with the fraction done, in [0, 1],
///   non-decreasing, possibly the same fraction many times: long algorithms
///   call it between their steps often enough (a few hundredths of a second
///   on a 100k-vertex mesh) that a cancel is honoured promptly; an empty
///   callback costs nothing;
/// - it asks the algorithm to stop by throwing densecorr::Cancelled (Mesh.h),
///   which the algorithm lets through unchanged, releasing what it held
///   (RAII), and leaves no state behind: calling it again runs afresh;
/// - inside a task of parallelFor, a callback should call
///   parallelCheckpoint(), so that the task stops when the loop does.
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
/// `poll()`, when given, is called on the calling thread about every
/// pollSeconds while tasks run (and, when the loop runs on the calling thread
/// alone, from the tasks' parallelCheckpoint() calls, as often): a caller
/// whose tasks take long reports progress and checks for a cancel there.
///
/// Stopping: once a task, `finished` or `poll` throws, no task that has not
/// started yet is started, and the running ones see parallelCheckpoint()
/// throw densecorr::Cancelled. When all running tasks have returned, the
/// exception of `finished` or `poll` is rethrown if either threw, else the
/// exception of the lowest index that threw, if any, not counting the
/// Cancelled that parallelCheckpoint() threw only because the loop was
/// stopping (so another task's error or cancel is what comes out, unchanged).
void parallelFor(int count, const std::function<void(int)>& task,
  const std::function<void(int)>& finished = {}, int threads = 0,
  const std::function<void()>& poll = {});

/// Sets how many threads this process uses where none is asked for: the
/// default of parallelFor's `threads`, and OpenBLAS's and OpenMP's counts
/// (as CHOLMOD's factorisations use them). For processes that share the
/// machine's cores, e.g. the ranks of an MPI job on one node: ranks x
/// threads = cores. `threads` < 1 restores the default, all the hardware's.
void setThreadsPerProcess(int threads);

/// How often parallelFor calls its `poll`.
constexpr double pollSeconds = 0.05;

/// For tasks of parallelFor that run long, to be called from their progress
/// callbacks (any thread): throws densecorr::Cancelled once the loop (or a
/// loop it is nested in) is stopping, so that a running task ends early; on
/// the calling thread of a loop run there alone, also runs its `poll` (at
/// most every pollSeconds), whose exception it passes on. Outside a task it
/// does nothing. Costs an atomic load and a clock read.
void parallelCheckpoint();

/// parallelFor over the parts of a mesh with one progress callback for the
/// whole loop: task(p, partProgress) gets a Core progress callback for its
/// own part (safe on any thread; it throws densecorr::Cancelled once the
/// loop is stopping), and `progress` (for the calling thread only) is called
/// with the mean fraction done, about every pollSeconds and as each part
/// ends; its exception (a cancel) stops the loop.
void parallelForParts(int count,
  const std::function<void(int, const std::function<void(double)>&)>& task,
  const std::function<void(double)>& progress);

} // namespace densecorr

#endif
