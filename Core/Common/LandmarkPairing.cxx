// SPDX-License-Identifier: GPL-3.0-or-later
// pairMeshLandmarks(): the landmarks of two meshes, each from a file of its
// own, made one landmark file by their labels.
#include "densecorr/MarkupsLandmarks.h"

#include "LandmarkFormat.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace densecorr
{

namespace
{
using detail::fail;
using detail::inQuotes;

/// For each point of `from`, the index of the point of `to` with its label,
/// or -1.
std::vector<int> partnersIn(const MeshLandmarks& from, const MeshLandmarks& to)
{
  std::unordered_map<std::string, int> indexOfLabel;
  for (std::size_t i = 0; i < to.points.size(); ++i)
  {
    indexOfLabel.emplace(to.points[i].label, static_cast<int>(i));
  }
  std::vector<int> partners;
  for (const MeshLandmarks::Point& point : from.points)
  {
    const auto found = indexOfLabel.find(point.label);
    partners.push_back(found == indexOfLabel.end() ? -1 : found->second);
  }
  return partners;
}

/// Every label of `from` must be in `to`: a landmark on one mesh only has
/// nothing to correspond to.
void requireLabelsIn(const MeshLandmarks& from, const char* fromSide, const MeshLandmarks& to,
  const char* toSide, const std::vector<int>& partners)
{
  constexpr int shownAtMost = 10;
  std::string missing;
  int count = 0;
  for (std::size_t i = 0; i < partners.size(); ++i)
  {
    if (partners[i] < 0 && ++count <= shownAtMost)
    {
      missing += (count == 1 ? "" : ", ") + inQuotes(from.points[i].label);
    }
  }
  if (count == 0)
  {
    return;
  }
  if (count > shownAtMost)
  {
    missing += " and " + std::to_string(count - shownAtMost) + " more";
  }
  fail(to.fileName + " (" + toSide + ")", "",
    std::string("has no landmark") + (count == 1 ? " " : "s ") + missing + " of " + from.fileName +
      " (" + fromSide + "): the two meshes' landmarks are matched by label, so both files must " +
      "give the same labels");
}

/// The labels of a curve, in order, for messages.
std::string curveLabels(const MeshLandmarks& landmarks, const MeshLandmarks::ClosedCurve& curve)
{
  std::string labels;
  for (const int point : curve.points)
  {
    labels += (labels.empty() ? "" : ", ") + landmarks.points[point].label;
  }
  return "(" + labels + ")";
}

/// Whether `target`, read from its point `start` on, forwards or backwards,
/// names the partners of `source`'s points in order.
bool sameCycle(const std::vector<int>& source, const std::vector<int>& target, std::size_t start,
  int direction, const std::vector<int>& partners)
{
  const long n = static_cast<long>(target.size());
  for (long k = 0; k < n; ++k)
  {
    const long at = ((static_cast<long>(start) + direction * k) % n + n) % n;
    if (partners[source[k]] != target[at])
    {
      return false;
    }
  }
  return true;
}

void requireSameCycle(const MeshLandmarks& source, const MeshLandmarks::ClosedCurve& sourceCurve,
  const MeshLandmarks& target, const MeshLandmarks::ClosedCurve& targetCurve,
  const std::vector<int>& partners)
{
  const std::vector<int>& s = sourceCurve.points;
  const std::vector<int>& t = targetCurve.points;
  std::size_t start = 0;
  while (start < t.size() && t[start] != partners[s[0]])
  {
    ++start;
  }
  if (s.size() == t.size() && sameCycle(s, t, start, 1, partners))
  {
    return;
  }
  const bool reversed = s.size() == t.size() && sameCycle(s, t, start, -1, partners);
  fail(source.fileName + " (source)", sourceCurve.where,
    "the closed curve " + curveLabels(source, sourceCurve) + " is " +
      curveLabels(target, targetCurve) + " in " + target.fileName + " (target, " +
      targetCurve.where + ")" + (reversed ? ", which runs the other way round" : "") +
      ": a closed curve must name the same labels in the same cyclic order on both meshes");
}

/// The source's closed curves as closed paths, each checked against the
/// target's curve through the same labels.
std::vector<std::vector<int>> pairCurves(
  const MeshLandmarks& source, const MeshLandmarks& target, const std::vector<int>& partners)
{
  // Labels are unique within a file, so a point is on one curve at most.
  std::vector<int> curveOfTargetPoint(target.points.size(), -1);
  for (std::size_t c = 0; c < target.closedCurves.size(); ++c)
  {
    for (const int point : target.closedCurves[c].points)
    {
      curveOfTargetPoint[point] = static_cast<int>(c);
    }
  }
  std::vector<bool> paired(target.closedCurves.size(), false);
  std::vector<std::vector<int>> paths;
  for (const MeshLandmarks::ClosedCurve& curve : source.closedCurves)
  {
    const int c = curveOfTargetPoint[partners[curve.points[0]]];
    if (c < 0)
    {
      fail(source.fileName + " (source)", curve.where,
        "the closed curve " + curveLabels(source, curve) + " has no counterpart in " +
          target.fileName + " (target): no closed curve there passes through " +
          inQuotes(source.points[curve.points[0]].label));
    }
    requireSameCycle(source, curve, target, target.closedCurves[c], partners);
    paired[c] = true;
    // The landmarks are the source's points, in order: its indices are theirs.
    paths.push_back(curve.points);
  }
  for (std::size_t c = 0; c < paired.size(); ++c)
  {
    if (!paired[c])
    {
      fail(target.fileName + " (target)", target.closedCurves[c].where,
        "the closed curve " + curveLabels(target, target.closedCurves[c]) +
          " has no counterpart in " + source.fileName + " (source)");
    }
  }
  return paths;
}

LandmarkLocation pointLocation(const Eigen::Vector3d& position)
{
  LandmarkLocation location;
  location.kind = LandmarkLocation::Kind::Point;
  location.point = position;
  return location;
}
} // namespace

LandmarkFile pairMeshLandmarks(const MeshLandmarks& source, const MeshLandmarks& target)
{
  const std::vector<int> partners = partnersIn(source, target);
  requireLabelsIn(source, "source", target, "target", partners);
  requireLabelsIn(target, "target", source, "source", partnersIn(target, source));
  LandmarkFile file;
  file.fileName = source.fileName + " and " + target.fileName;
  for (std::size_t i = 0; i < source.points.size(); ++i)
  {
    file.landmarks.push_back({source.points[i].label, pointLocation(source.points[i].position),
      pointLocation(target.points[partners[i]].position)});
  }
  file.closedPaths = pairCurves(source, target, partners);
  return file;
}

LandmarkFile readLandmarkPair(const std::string& sourceFile, const std::string& targetFile)
{
  // One after the other: an error names the source's file before the target's.
  const MeshLandmarks source = readMeshLandmarks(sourceFile);
  return pairMeshLandmarks(source, readMeshLandmarks(targetFile));
}

} // namespace densecorr
