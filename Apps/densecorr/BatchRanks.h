// SPDX-License-Identifier: GPL-3.0-or-later
// The processes of densecorr batch: one, or the ranks of an MPI job
// (mpirun -np N densecorr batch ...), handed targets one at a time.
#ifndef densecorr_app_BatchRanks_h
#define densecorr_app_BatchRanks_h

#include <memory>
#include <string>
#include <vector>

namespace densecorr::app
{

class BatchRanks
{
public:
  /// Joins the MPI job when the process was started by an MPI launcher, or
  /// when its host has joined one already (pvbatch --mpi calling
  /// densecorr.batch), and densecorr was built with MPI; otherwise it is the
  /// only rank. MPI, once joined, is left when the process exits.
  BatchRanks();
  ~BatchRanks();
  BatchRanks(const BatchRanks&) = delete;
  BatchRanks& operator=(const BatchRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The next target for this rank to map, from a counter rank 0 holds, so
  /// that a rank with slow targets takes fewer of them; `count` or more
  /// when none is left.
  int nextTarget();
  /// Each rank's `text`, on rank 0 in rank order (elsewhere: empty).
  std::vector<std::string> gather(const std::string& text) const;
  /// Rank 0's `value`, on every rank.
  int broadcast(int value) const;
  /// Holds every rank until all reach it.
  void barrier() const;

private:
  struct Counter;
  std::unique_ptr<Counter> counter_;
  int rank_ = 0;
  int size_ = 1;
  int next_ = 0;
};

} // namespace densecorr::app

#endif
