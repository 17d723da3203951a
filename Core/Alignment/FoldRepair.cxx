// SPDX-License-Identifier: GPL-3.0-or-later
#include "FoldRepair.h"

#include "densecorr/Geometry.h"
#include "densecorr/HalfedgeTopology.h"

#include <set>

namespace densecorr
{

std::set<int> foldedCorners(const Triangles& F, const Points2& uv)
{
  std::set<int> corners;
  for (int f = 0; f < F.rows(); ++f)
  {
    if (isFlipped(F, uv, f))
    {
      for (int k = 0; k < 3; ++k)
      {
        corners.insert(F(f, k));
      }
    }
  }
  return corners;
}

namespace
{

/// One Gauss-Seidel sweep: each free vertex of `region` to the mean of its
/// neighbours.
void relaxOnce(const std::set<int>& region, const std::vector<std::vector<int>>& around,
  const std::vector<bool>& pinned, Points2& uv)
{
  for (const int v : region)
  {
    if (pinned[v])
    {
      continue;
    }
    Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
    for (const int w : around[v])
    {
      mean += uv.row(w);
    }
    uv.row(v) = mean / static_cast<double>(around[v].size());
  }
}

} // namespace

int repairFolds(const Triangles& F, Points2& uv, const std::vector<bool>& pinned, int maxRings)
{
  const int vertexCount = static_cast<int>(uv.rows());
  const auto around = vertexNeighbours(F, vertexCount);
  std::set<int> region = foldedCorners(F, uv);
  // Relaxing a region that is not convex can fold more than it unfolds:
  // the result is the best state met, never worse than the start.
  const Points2 start = uv;
  Points2 best = uv;
  int fewest = countFlipped(F, uv);
  const auto keepBest = [&]()
  {
    const int folds = countFlipped(F, uv);
    if (folds < fewest)
    {
      fewest = folds;
      best = uv;
    }
  };
  for (int ring = 0; ring <= maxRings && !region.empty() && fewest > 0; ++ring)
  {
    for (int sweep = 0; sweep < 100; ++sweep)
    {
      relaxOnce(region, around, pinned, uv);
      if (sweep % 10 == 9)
      {
        keepBest();
        if (fewest == 0)
        {
          break;
        }
      }
    }
    const std::size_t before = region.size();
    std::set<int> grown = region;
    for (const int v : region)
    {
      grown.insert(around[v].begin(), around[v].end());
    }
    region.swap(grown);
    if (region.size() == before && ring > 0)
    {
      break;
    }
  }
  uv = best;
  int moved = 0;
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    moved += uv.row(v) != start.row(v) ? 1 : 0;
  }
  return moved;
}

} // namespace densecorr
