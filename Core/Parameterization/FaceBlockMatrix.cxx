// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceBlockMatrix.h"

#include <SuiteSparse_config.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>

namespace densecorr::detail
{

namespace
{
/// CHOLMOD's arrays of at least this many bytes go on transparent huge pages.
constexpr std::size_t hugePage = std::size_t(2) << 20;
constexpr std::size_t hugeArray = 16 * hugePage;

void* allocateOnHugePages(std::size_t size)
{
  if (size < hugeArray)
  {
    return std::malloc(size);
  }
  const std::size_t rounded = (size + hugePage - 1) / hugePage * hugePage;
  void* memory = std::aligned_alloc(hugePage, rounded);
#ifdef MADV_HUGEPAGE
  if (memory != nullptr)
  {
    madvise(memory, rounded, MADV_HUGEPAGE);
  }
#endif
  return memory;
}

void* allocateZeroedOnHugePages(std::size_t count, std::size_t size)
{
  if (size != 0 && count > std::numeric_limits<std::size_t>::max() / size)
  {
    return nullptr;
  }
  if (count * size < hugeArray)
  {
    return std::calloc(count, size);
  }
  void* memory = allocateOnHugePages(count * size);
  if (memory != nullptr)
  {
    std::memset(memory, 0, count * size);
  }
  return memory;
}

/// Puts CHOLMOD's factors on transparent huge pages, unless the host
/// process gave SuiteSparse an allocator of its own. A factor is written
/// once, just after it is allocated, so that every 4 KiB page of it costs a
/// page fault: on a 1M-triangle part they took about half of each
/// factorisation (in the kernel, zeroing), and a 1M-vertex pair mapped in
/// 95 s instead of 107 s with 2 MiB pages. The memory stays freeable by
/// free(), so CHOLMOD's free and realloc are kept.
void allocateFactorsOnHugePages()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      if (SuiteSparse_config.malloc_func == &std::malloc &&
        SuiteSparse_config.calloc_func == &std::calloc)
      {
        SuiteSparse_config.malloc_func = allocateOnHugePages;
        SuiteSparse_config.calloc_func = allocateZeroedOnHugePages;
      }
    });
}

constexpr std::array<std::array<int, 2>, 6> cornerPairs{
  {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};

std::uint64_t pairKey(int column, int row)
{
  return (static_cast<std::uint64_t>(column) << 32) | static_cast<std::uint32_t>(row);
}

/// The distinct pairs of different unknowns that share a triangle, sorted by
/// column (the smaller unknown), then row.
std::vector<std::uint64_t> neighbourPairs(const std::vector<int>& cornerUnknown)
{
  const int faceCount = static_cast<int>(cornerUnknown.size() / 3);
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * faceCount);
  for (int f = 0; f < faceCount; ++f)
  {
    for (int p = 3; p < 6; ++p)
    {
      const int a = cornerUnknown[3 * f + cornerPairs[p][0]];
      const int b = cornerUnknown[3 * f + cornerPairs[p][1]];
      if (a >= 0 && b >= 0)
      {
        keys.push_back(pairKey(std::min(a, b), std::max(a, b)));
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

/// Per unknown c, where its pairs begin in `keys` (and, at c + 1, end).
std::vector<int> firstPairOfColumn(const std::vector<std::uint64_t>& keys, int unknownCount)
{
  std::vector<int> firstKey(unknownCount + 1, 0);
  for (const auto key : keys)
  {
    ++firstKey[(key >> 32) + 1];
  }
  for (int c = 0; c < unknownCount; ++c)
  {
    firstKey[c + 1] += firstKey[c];
  }
  return firstKey;
}

/// Column 2c holds the diagonal block's two lower entries, then two rows per
/// neighbour r > c; column 2c + 1 holds one diagonal entry, then the same.
void buildPattern(Eigen::SparseMatrix<double>& matrix, const std::vector<std::uint64_t>& keys,
  const std::vector<int>& firstKey, int unknownCount)
{
  const int nonZeros = 3 * unknownCount + 4 * static_cast<int>(keys.size());
  matrix.resizeNonZeros(nonZeros);
  int* outer = matrix.outerIndexPtr();
  int* inner = matrix.innerIndexPtr();
  int position = 0;
  for (int c = 0; c < unknownCount; ++c)
  {
    for (int half = 0; half < 2; ++half)
    {
      outer[2 * c + half] = position;
      for (int row = 2 * c + half; row < 2 * c + 2; ++row)
      {
        inner[position++] = row;
      }
      for (int key = firstKey[c]; key < firstKey[c + 1]; ++key)
      {
        const int r = static_cast<int>(keys[key] & 0xffffffffu);
        inner[position++] = 2 * r;
        inner[position++] = 2 * r + 1;
      }
    }
  }
  outer[2 * unknownCount] = position;
}

/// A fill-reducing ordering of the nodes of a graph, given by the lower
/// triangle of its symmetric pattern, by METIS's nested dissection:
/// node order[k] is eliminated k-th; empty when CHOLMOD fails. CHOLMOD's
/// default, AMD unless that fills badly, keeps AMD on the graph of a
/// 500k-triangle part and fills 13% more memory for no time saved.
/// One ordering at a time: METIS's random number generator is global, so
/// that parts flattened at once got different orderings, and so results
/// differing in the last bits, from one run to the next.
std::vector<int> nestedDissection(Eigen::SparseMatrix<double>& pattern)
{
  static std::mutex metisMutex;
  const std::lock_guard<std::mutex> lock(metisMutex);
  cholmod_common common;
  cholmod_start(&common);
  common.supernodal = CHOLMOD_SIMPLICIAL;
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_METIS;
  cholmod_sparse view = Eigen::viewAsCholmod(pattern);
  view.stype = -1;
  cholmod_factor* factor = cholmod_analyze(&view, &common);
  std::vector<int> order;
  if (factor != nullptr && common.status == CHOLMOD_OK)
  {
    const int* perm = static_cast<const int*>(factor->Perm);
    order.assign(perm, perm + pattern.rows());
  }
  cholmod_free_factor(&factor, &common);
  cholmod_finish(&common);
  return order;
}

/// nestedDissection of the graph of the blocks of `lower` (2 by 2, block c
/// on rows 2c and 2c + 1).
std::vector<int> blockOrdering(const Eigen::SparseMatrix<double>& lower)
{
  const int blocks = static_cast<int>(lower.rows() / 2);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(lower.nonZeros() / 3 + blocks));
  for (int column = 0; column < lower.outerSize(); column += 2)
  {
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, column); it; ++it)
    {
      if (it.row() % 2 == 0)
      {
        entries.emplace_back(static_cast<int>(it.row() / 2), column / 2, 1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> pattern(blocks, blocks);
  pattern.setFromTriplets(entries.begin(), entries.end());
  return nestedDissection(pattern);
}
} // namespace

std::vector<int> vertexOrdering(const Triangles& F, int vertexCount)
{
  std::vector<int> corners(3 * F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      corners[3 * f + k] = F(f, k);
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (const std::uint64_t key : neighbourPairs(corners))
  {
    entries.emplace_back(static_cast<int>(key & 0xffffffffu), static_cast<int>(key >> 32), 1.0);
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    entries.emplace_back(v, v, 1.0);
  }
  Eigen::SparseMatrix<double> pattern(vertexCount, vertexCount);
  pattern.setFromTriplets(entries.begin(), entries.end());
  return nestedDissection(pattern);
}

std::vector<int> unknownOrdering(
  const std::vector<int>& vertexOrder, const std::vector<int>& unknownOfVertex)
{
  std::vector<int> order;
  order.reserve(unknownOfVertex.size());
  for (const int v : vertexOrder)
  {
    if (v < static_cast<int>(unknownOfVertex.size()) && unknownOfVertex[v] >= 0)
    {
      order.push_back(unknownOfVertex[v]);
    }
  }
  return order;
}

SparseCholesky::SparseCholesky(
  const Eigen::SparseMatrix<double>& lower, const std::vector<int>& blockOrder)
{
  analyzePattern(lower, blockOrder);
  factorize(lower);
}

void SparseCholesky::analyzePattern(
  const Eigen::SparseMatrix<double>& lower, const std::vector<int>& blockOrder)
{
  allocateFactorsOnHugePages();
  const std::vector<int> order = blockOrder.empty() ? blockOrdering(lower) : blockOrder;
  permutation_.resize(static_cast<int>(lower.rows()));
  if (order.size() * 2 != static_cast<std::size_t>(lower.rows()))
  {
    permutation_.setIdentity(); // CHOLMOD could not order the blocks: let it order the rows
  }
  else
  {
    for (int k = 0; k < static_cast<int>(order.size()); ++k)
    {
      permutation_.indices()[2 * order[k]] = 2 * k;
      permutation_.indices()[2 * order[k] + 1] = 2 * k + 1;
    }
    cholmod_common& common = solver_.cholmod();
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_NATURAL;
    common.postorder = 1;
  }
  permuted_.resize(lower.rows(), lower.cols());
  permuted_.selfadjointView<Eigen::Lower>() =
    lower.selfadjointView<Eigen::Lower>().twistedBy(permutation_);
  solver_.analyzePattern(permuted_);
}

void SparseCholesky::factorize(const Eigen::SparseMatrix<double>& lower)
{
  permuted_.selfadjointView<Eigen::Lower>() =
    lower.selfadjointView<Eigen::Lower>().twistedBy(permutation_);
  solver_.factorize(permuted_);
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& rhs) const
{
  const Eigen::VectorXd permutedRhs = permutation_ * rhs;
  const Eigen::VectorXd permutedSolution = solver_.solve(permutedRhs);
  return permutation_.inverse() * permutedSolution;
}

FaceBlockMatrix::FaceBlockMatrix(
  const Triangles& F, const std::vector<int>& unknownOfVertex, int unknownCount)
  : matrix_(2 * unknownCount, 2 * unknownCount)
  , cornerUnknown_(3 * F.rows())
  , offsets_(F.rows())
{
  const int faceCount = static_cast<int>(F.rows());
  for (int f = 0; f < faceCount; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      cornerUnknown_[3 * f + k] = unknownOfVertex[F(f, k)];
    }
  }
  const std::vector<std::uint64_t> keys = neighbourPairs(cornerUnknown_);
  const std::vector<int> firstKey = firstPairOfColumn(keys, unknownCount);
  buildPattern(matrix_, keys, firstKey, unknownCount);
  setZero();

  const int* outer = matrix_.outerIndexPtr();
  for (int f = 0; f < faceCount; ++f)
  {
    for (int p = 0; p < 6; ++p)
    {
      const int a = unknown(f, cornerPairs[p][0]);
      const int b = unknown(f, cornerPairs[p][1]);
      auto& offset = offsets_[f];
      if (a < 0 || b < 0)
      {
        offset[2 * p] = offset[2 * p + 1] = -1;
        continue;
      }
      const int column = std::min(a, b);
      if (a == b)
      {
        offset[2 * p] = outer[2 * column];
        offset[2 * p + 1] = outer[2 * column + 1];
        continue;
      }
      const auto found =
        std::lower_bound(keys.begin(), keys.end(), pairKey(column, std::max(a, b)));
      const int rank = static_cast<int>(found - keys.begin()) - firstKey[column];
      offset[2 * p] = outer[2 * column] + 2 + 2 * rank;
      offset[2 * p + 1] = outer[2 * column + 1] + 1 + 2 * rank;
    }
  }
}

void FaceBlockMatrix::add(int f, const Eigen::Matrix<double, 6, 6>& contribution)
{
  double* values = matrix_.valuePtr();
  const auto& offset = offsets_[f];
  for (int p = 0; p < 6; ++p)
  {
    const int first = offset[2 * p];
    if (first < 0)
    {
      continue;
    }
    const int second = offset[2 * p + 1];
    int row = cornerPairs[p][0];
    int column = cornerPairs[p][1];
    if (row == column)
    {
      values[first] += contribution(2 * row, 2 * row);
      values[first + 1] += contribution(2 * row + 1, 2 * row);
      values[second] += contribution(2 * row + 1, 2 * row + 1);
      continue;
    }
    if (unknown(f, row) < unknown(f, column))
    {
      std::swap(row, column);
    }
    values[first] += contribution(2 * row, 2 * column);
    values[first + 1] += contribution(2 * row + 1, 2 * column);
    values[second] += contribution(2 * row, 2 * column + 1);
    values[second + 1] += contribution(2 * row + 1, 2 * column + 1);
  }
}

} // namespace densecorr::detail
