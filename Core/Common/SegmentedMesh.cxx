// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/SegmentedMesh.h"

#include "densecorr/ClosestPoint.h"

#include <algorithm>

namespace densecorr
{

namespace
{
/// An input weight this small on a point the image's input triangle lacks is
/// round-off of the cutter, not a location elsewhere.
constexpr double carryTolerance = 1e-12;
} // namespace

Eigen::Vector3d carryToInputTriangle(const Triangles& inputTriangles, const Points& positions,
  int input, const Eigen::Vector3i& cornerTriangles, const Eigen::Matrix3d& cornerWeights,
  const Eigen::Vector3d& weights, const Eigen::Vector3d& image)
{
  Eigen::Vector3d result = Eigen::Vector3d::Zero();
  bool shared = true;
  for (int k = 0; k < 3 && shared; ++k)
  {
    for (int j = 0; j < 3 && shared && weights[k] > 0.0; ++j)
    {
      const double weight = cornerWeights(k, j);
      if (weight <= carryTolerance)
      {
        continue;
      }
      const int id = inputTriangles(cornerTriangles[k], j);
      int slot = 0;
      while (slot < 3 && inputTriangles(input, slot) != id)
      {
        ++slot;
      }
      shared = slot < 3;
      if (shared)
      {
        result[slot] += weights[k] * weight;
      }
    }
  }
  if (shared && result.sum() > 0.0)
  {
    return result / result.sum();
  }
  const auto corner = [&](int k) -> Eigen::Vector3d
  { return positions.row(inputTriangles(input, k)).transpose(); };
  Eigen::Vector3d projected;
  closestPointOnTriangle(image, corner(0), corner(1), corner(2), &projected);
  return projected;
}

std::vector<std::vector<int>> trianglesOfParts(
  const Indices& partOfTriangle, const std::string& what)
{
  std::vector<std::vector<int>> parts(1);
  for (Eigen::Index f = 0; f < partOfTriangle.size(); ++f)
  {
    const int part = partOfTriangle[f];
    // Every part has a triangle, so no id reaches the triangle count:
    // checked before the id sizes anything.
    if (part < 0 || part >= partOfTriangle.size())
    {
      throw Error(what + ": triangle " + std::to_string(f) + " has the part id " +
        std::to_string(part) + ", outside 0 to " + std::to_string(partOfTriangle.size() - 1) +
        " (one part at least per triangle)");
    }
    if (part >= static_cast<int>(parts.size()))
    {
      parts.resize(part + 1);
    }
    parts[part].push_back(static_cast<int>(f));
  }
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (parts[p].empty())
    {
      throw Error(
        what + ": part " + std::to_string(p) + " has no triangles (part ids must be 0, 1, 2, ...)");
    }
  }
  return parts;
}

PartIndex indexPart(const Triangles& whole, int pointCount, const std::vector<int>& triangles)
{
  PartIndex part;
  std::vector<int> local(pointCount, -1);
  part.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& id = local[whole(triangles[t], k)];
      if (id < 0)
      {
        id = static_cast<int>(part.globalPoint.size());
        part.globalPoint.push_back(whole(triangles[t], k));
      }
      part.triangles(static_cast<Eigen::Index>(t), k) = id;
    }
  }
  return part;
}

std::vector<PartIndex> indexParts(
  const Triangles& whole, int pointCount, const std::vector<std::vector<int>>& partTriangles)
{
  std::vector<PartIndex> parts;
  for (const auto& triangles : partTriangles)
  {
    parts.push_back(indexPart(whole, pointCount, triangles));
  }
  return parts;
}

std::vector<PartIndex> indexParts(const SegmentedMesh& mesh, const std::string& what)
{
  return indexParts(mesh.triangles, mesh.pointCount(), trianglesOfParts(mesh.partOfTriangle, what));
}

std::vector<std::vector<int>> partLandmarkSets(const SegmentedMesh& mesh)
{
  std::vector<std::vector<int>> sets;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const auto part = static_cast<std::size_t>(mesh.partOfTriangle[f]);
    if (part >= sets.size())
    {
      sets.resize(part + 1);
    }
    for (int k = 0; k < 3; ++k)
    {
      const int landmark = mesh.landmarkOfPoint[mesh.triangles(f, k)];
      if (landmark >= 0)
      {
        sets[part].push_back(landmark);
      }
    }
  }
  for (auto& set : sets)
  {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  return sets;
}

} // namespace densecorr
