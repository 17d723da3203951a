// SPDX-License-Identifier: GPL-3.0-or-later
#include "BatchRanks.h"

#include "densecorr/Mesh.h"
#include "densecorr/Parallel.h"

#include <cstdlib>
#include <thread>

#ifdef DENSECORR_USE_MPI
// The C interface only: the deprecated C++ bindings need a library of their own.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace densecorr::app
{

namespace
{
/// Whether an MPI launcher started this process: only then is MPI joined,
/// so that the binary runs as itself without mpirun.
bool launchedByMPI()
{
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
  {
    if (std::getenv(variable))
    {
      return true;
    }
  }
  return false;
}

/// The ranks on this machine share its cores: ranks x threads = cores.
void shareTheCores(int ranksHere)
{
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  densecorr::setThreadsPerProcess(std::max(1, cores / std::max(1, ranksHere)));
}
} // namespace

#ifdef DENSECORR_USE_MPI
struct BatchRanks::Counter
{
  MPI_Win window = MPI_WIN_NULL;
  int* value = nullptr;
};

/// MPI can be joined once per process only, and a host may run several
/// batches (densecorr.batch from Python): MPI is left at the process's exit.
void finalizeMPIAtExit()
{
  std::atexit(
    []
    {
      int finalized = 0;
      MPI_Finalized(&finalized);
      if (!finalized)
      {
        MPI_Finalize();
      }
    });
}

BatchRanks::BatchRanks()
{
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized && !launchedByMPI())
  {
    return;
  }
  if (!initialized)
  {
    MPI_Init(nullptr, nullptr);
    finalizeMPIAtExit();
  }
  counter_ = std::make_unique<Counter>();
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  int ranksHere = 1;
  MPI_Comm_size(node, &ranksHere);
  MPI_Comm_free(&node);
  shareTheCores(ranksHere);
  MPI_Win_allocate(rank_ == 0 ? sizeof(int) : 0, sizeof(int), MPI_INFO_NULL, MPI_COMM_WORLD,
    &counter_->value, &counter_->window);
  if (rank_ == 0)
  {
    MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, counter_->window);
    *counter_->value = 0;
    MPI_Win_unlock(0, counter_->window);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

BatchRanks::~BatchRanks()
{
  if (counter_)
  {
    MPI_Win_free(&counter_->window);
  }
}

int BatchRanks::nextTarget()
{
  if (!counter_)
  {
    return next_++;
  }
  const int one = 1;
  int taken = 0;
  MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, counter_->window);
  MPI_Fetch_and_op(&one, &taken, MPI_INT, 0, 0, MPI_SUM, counter_->window);
  MPI_Win_unlock(0, counter_->window);
  return taken;
}

std::vector<std::string> BatchRanks::gather(const std::string& text) const
{
  if (!counter_)
  {
    return {text};
  }
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(rank_ == 0 ? size_ : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(lengths.size() + 1, 0);
  for (std::size_t r = 0; r < lengths.size(); ++r)
  {
    offsets[r + 1] = offsets[r] + lengths[r];
  }
  std::string all(static_cast<std::size_t>(offsets.back()), '\0');
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
    0, MPI_COMM_WORLD);
  std::vector<std::string> texts;
  for (std::size_t r = 0; r < lengths.size(); ++r)
  {
    texts.push_back(all.substr(offsets[r], lengths[r]));
  }
  return texts;
}

int BatchRanks::broadcast(int value) const
{
  if (counter_)
  {
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  }
  return value;
}

void BatchRanks::barrier() const
{
  if (counter_)
  {
    MPI_Barrier(MPI_COMM_WORLD);
  }
}
#else
struct BatchRanks::Counter
{
};

BatchRanks::BatchRanks()
{
  if (launchedByMPI())
  {
    // Started by mpirun, but built without MPI: every process would map
    // every target; say so rather than race.
    throw Error("densecorr batch: started by an MPI launcher, but this densecorr was built "
                "without MPI (DENSECORR_USE_MPI); run it without mpirun, or build it with MPI");
  }
}

BatchRanks::~BatchRanks() = default;

int BatchRanks::nextTarget()
{
  return next_++;
}

std::vector<std::string> BatchRanks::gather(const std::string& text) const
{
  return {text};
}

int BatchRanks::broadcast(int value) const
{
  return value;
}

void BatchRanks::barrier() const {}
#endif

} // namespace densecorr::app
