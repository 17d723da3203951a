// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/BoundaryTransfer.h"

#include "densecorr/AngleReconstruction.h"
#include "densecorr/PartBoundary.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
double signedArea(const Triangles& F, const Points2& uv, int f)
{
  const Eigen::Vector2d a = uv.row(F(f, 0));
  const Eigen::Vector2d b = uv.row(F(f, 1));
  const Eigen::Vector2d c = uv.row(F(f, 2));
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

std::string landmarkName(int landmark, const std::vector<std::string>& names)
{
  return landmark < static_cast<int>(names.size()) ? "'" + names[landmark] + "'"
                                                    : std::to_string(landmark);
}

std::string landmarkCycle(const PartBoundary& boundary, const std::vector<std::string>& names)
{
  std::ostringstream text;
  bool first = true;
  for (int i = 0; i < boundary.size(); ++i)
  {
    if (boundary.landmark[i] >= 0)
    {
      text << (first ? "" : " ") << landmarkName(boundary.landmark[i], names);
      first = false;
    }
  }
  return text.str();
}

/// Each arc of `moving` must be an arc of `reference`, in the same direction.
void requireSameCycle(
  const PartBoundary& reference, const PartBoundary& moving, const std::vector<std::string>& names)
{
  for (int i = 0; i < moving.size(); ++i)
  {
    if (moving.landmark[i] < 0)
    {
      continue;
    }
    const int a = moving.landmark[i];
    const int b = moving.landmark[moving.arcEnd(i)];
    if (reference.findArc(a, b) >= 0)
    {
      continue;
    }
    std::ostringstream message;
    message << "the boundary landmarks are not in the same cyclic order on both sides: landmark "
            << a << " is followed by landmark " << b << " on one side but not on the other";
    if (reference.findArc(b, a) >= 0)
    {
      message << ", where they come in the opposite order (a flipped correspondence: are both "
                 "meshes oriented the same way?)";
    }
    message << "; landmarks around the boundaries: (" << landmarkCycle(moving, names) << ") and ("
            << landmarkCycle(reference, names) << ")";
    throw Error(message.str());
  }
}

std::vector<std::vector<int>> neighbours(const Triangles& F, int vertexCount)
{
  std::vector<std::vector<int>> around(vertexCount);
  for (int f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      around[F(f, k)].push_back(F(f, (k + 1) % 3));
      around[F(f, k)].push_back(F(f, (k + 2) % 3));
    }
  }
  for (auto& list : around)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return around;
}

/// Relaxes the free vertices around folded triangles towards the average of
/// their neighbours, growing the region ring by ring, until nothing folds.
int repairFolds(const Triangles& F, Points2& uv, const std::vector<bool>& pinned)
{
  const int vertexCount = static_cast<int>(uv.rows());
  const auto around = neighbours(F, vertexCount);
  std::set<int> region;
  for (int f = 0; f < F.rows(); ++f)
  {
    if (signedArea(F, uv, f) <= 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        region.insert(F(f, k));
      }
    }
  }
  std::set<int> moved;
  for (int ring = 0; !region.empty() && countFlipped(F, uv) > 0; ++ring)
  {
    for (int sweep = 0; sweep < 100; ++sweep)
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
        moved.insert(v);
      }
      if (sweep % 10 == 9 && countFlipped(F, uv) == 0)
      {
        return static_cast<int>(moved.size());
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
  return static_cast<int>(moved.size());
}
} // namespace

int countFlipped(const Triangles& triangles, const Points2& uv)
{
  int flipped = 0;
  for (int f = 0; f < triangles.rows(); ++f)
  {
    flipped += signedArea(triangles, uv, f) <= 0.0 ? 1 : 0;
  }
  return flipped;
}

BoundaryTransferResult transferBoundary(
  const FlatPart& reference, const FlatPart& moving, const std::vector<std::string>& names)
{
  const PartBoundary referenceBoundary =
    partBoundary(reference.positions, reference.triangles, reference.landmark);
  const PartBoundary movingBoundary =
    partBoundary(moving.positions, moving.triangles, moving.landmark);
  requireSameCycle(referenceBoundary, movingBoundary, names);

  BoundaryTransferResult result;
  const int boundarySize = movingBoundary.size();
  Indices pinned(boundarySize);
  Points2 pinnedUV(boundarySize, 2);
  for (int i = 0; i < boundarySize; ++i)
  {
    const int a = movingBoundary.landmark[movingBoundary.arcStart[i]];
    const int b = movingBoundary.landmark[movingBoundary.arcEnd(movingBoundary.arcStart[i])];
    const auto at =
      pointAtRatio(referenceBoundary, referenceBoundary.findArc(a, b), movingBoundary.ratio[i]);
    const Eigen::RowVector2d from = reference.uv.row(referenceBoundary.loop[at.position]);
    const Eigen::RowVector2d to =
      reference.uv.row(referenceBoundary.loop[referenceBoundary.next(at.position)]);
    pinned[i] = movingBoundary.loop[i];
    pinnedUV.row(i) = (1.0 - at.t) * from + at.t * to;
  }
  result.boundaryVertices = boundarySize;

  // The shape to keep is the moving part's own flattening: its planar angles.
  Points flat = Points::Zero(moving.uv.rows(), 3);
  flat.leftCols<2>() = moving.uv;
  result.uv =
    reconstructFromAngles(moving.triangles, cornerAngles(flat, moving.triangles), pinned, pinnedUV);
  result.flippedBeforeRepair = countFlipped(moving.triangles, result.uv);
  if (result.flippedBeforeRepair > 0)
  {
    std::vector<bool> isPinned(moving.uv.rows(), false);
    for (int i = 0; i < boundarySize; ++i)
    {
      isPinned[pinned[i]] = true;
    }
    result.repairedVertices = repairFolds(moving.triangles, result.uv, isPinned);
  }
  result.flipped = countFlipped(moving.triangles, result.uv);
  return result;
}

} // namespace densecorr
