// SPDX-License-Identifier: GPL-3.0-or-later
// pairMeshLandmarks(): the landmarks of two meshes, each from a file of its
// own, made one landmark file by their labels.
#include "densecorr/MarkupsLandmarks.h"

#include "LandmarkFormat.h"

#include <algorithm>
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
std::string curveLabels(const MeshLandmarks& landmarks, const MeshLandmarks::Curve& curve)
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

/// Whether `targetCurve` names the partners of `sourceCurve`'s points in the
/// same cyclic order (from any start, forwards).
bool sameCurve(const MeshLandmarks::ClosedCurve& sourceCurve,
  const MeshLandmarks::ClosedCurve& targetCurve, const std::vector<int>& partners, int direction)
{
  const std::vector<int>& s = sourceCurve.points;
  const std::vector<int>& t = targetCurve.points;
  const auto start = std::find(t.begin(), t.end(), partners[s[0]]);
  return s.size() == t.size() && start != t.end() &&
    sameCycle(s, t, static_cast<std::size_t>(start - t.begin()), direction, partners);
}

[[noreturn]] void failCurveOrder(const MeshLandmarks& source,
  const MeshLandmarks::ClosedCurve& sourceCurve, const MeshLandmarks& target,
  const MeshLandmarks::ClosedCurve& targetCurve, const std::vector<int>& partners)
{
  const bool reversed = sameCurve(sourceCurve, targetCurve, partners, -1);
  fail(source.fileName + " (source)", sourceCurve.where,
    "the closed curve " + curveLabels(source, sourceCurve) + " is " +
      curveLabels(target, targetCurve) + " in " + target.fileName + " (target, " +
      targetCurve.where + ")" + (reversed ? ", which runs the other way round" : "") +
      ": a closed curve must name the same labels in the same cyclic order on both meshes");
}

/// The target's closed curve that pairs with `curve`, among those not yet
/// paired and passing through the partner of its first point; an error
/// when there is none, or when none names the labels in the same order.
std::size_t counterpartOf(const MeshLandmarks& source, const MeshLandmarks::ClosedCurve& curve,
  const MeshLandmarks& target, const std::vector<int>& partners, const std::vector<bool>& paired)
{
  const int first = partners[curve.points[0]];
  std::vector<std::size_t> through;
  for (std::size_t c = 0; c < target.closedCurves.size(); ++c)
  {
    const std::vector<int>& points = target.closedCurves[c].points;
    if (!paired[c] && std::find(points.begin(), points.end(), first) != points.end())
    {
      if (sameCurve(curve, target.closedCurves[c], partners, 1))
      {
        return c;
      }
      through.push_back(c);
    }
  }
  if (through.empty())
  {
    fail(source.fileName + " (source)", curve.where,
      "the closed curve " + curveLabels(source, curve) + " has no counterpart in " +
        target.fileName + " (target): no closed curve there passes through " +
        inQuotes(source.points[curve.points[0]].label));
  }
  failCurveOrder(source, curve, target, target.closedCurves[through.front()], partners);
}

/// The source's closed curves as closed paths, each checked against the
/// target's curve through the same labels.
std::vector<std::vector<int>> pairCurves(
  const MeshLandmarks& source, const MeshLandmarks& target, const std::vector<int>& partners)
{
  std::vector<bool> paired(target.closedCurves.size(), false);
  std::vector<std::vector<int>> paths;
  for (const MeshLandmarks::ClosedCurve& curve : source.closedCurves)
  {
    paired[counterpartOf(source, curve, target, partners, paired)] = true;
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

/// Whether `targetCurve` names the partners of `sourceCurve`'s points in the
/// same order (direction 1) or in the reverse order (-1): an open curve has
/// a start and a tip, so no other start will do.
bool sameOpenCurve(const MeshLandmarks::OpenCurve& sourceCurve,
  const MeshLandmarks::OpenCurve& targetCurve, const std::vector<int>& partners, int direction)
{
  const std::vector<int>& s = sourceCurve.points;
  const std::vector<int>& t = targetCurve.points;
  if (s.size() != t.size())
  {
    return false;
  }
  for (std::size_t k = 0; k < s.size(); ++k)
  {
    if (partners[s[k]] != t[direction > 0 ? k : t.size() - 1 - k])
    {
      return false;
    }
  }
  return true;
}

/// The source's open curves as open paths, each checked against the
/// target's open curve through the same labels in the same order.
std::vector<std::vector<int>> pairOpenCurves(
  const MeshLandmarks& source, const MeshLandmarks& target, const std::vector<int>& partners)
{
  std::vector<bool> paired(target.openCurves.size(), false);
  std::vector<std::vector<int>> paths;
  for (const MeshLandmarks::OpenCurve& curve : source.openCurves)
  {
    bool found = false;
    for (std::size_t c = 0; c < target.openCurves.size() && !found; ++c)
    {
      if (!paired[c] && sameOpenCurve(curve, target.openCurves[c], partners, 1))
      {
        paired[c] = found = true;
      }
    }
    if (!found)
    {
      const auto reversed = std::find_if(target.openCurves.begin(), target.openCurves.end(),
        [&](const MeshLandmarks::OpenCurve& other)
        { return sameOpenCurve(curve, other, partners, -1); });
      fail(source.fileName + " (source)", curve.where,
        "the open curve " + curveLabels(source, curve) + " has no counterpart in " +
          target.fileName + " (target)" +
          (reversed != target.openCurves.end()
              ? ": " + reversed->where + " there runs the other way round"
              : std::string()) +
          ": an open curve must name the same labels in the same order on both meshes");
    }
    paths.push_back(curve.points);
  }
  for (std::size_t c = 0; c < paired.size(); ++c)
  {
    if (!paired[c])
    {
      fail(target.fileName + " (target)", target.openCurves[c].where,
        "the open curve " + curveLabels(target, target.openCurves[c]) + " has no counterpart in " +
          source.fileName + " (source)");
    }
  }
  return paths;
}

/// The paths of the pair drawn as one kind of curve (each mesh's `curves`:
/// its closed or its open ones): both meshes', paired by `pair`, or the one
/// mesh's that draws any, in the source's landmark indices. Either mesh's
/// open curves are valid with its own closed curves (checkMeshLandmarks),
/// which are the pair's: so are the pair's open paths.
template <typename Pair>
std::vector<std::vector<int>> pathsOf(const MeshLandmarks& source, const MeshLandmarks& target,
  std::vector<MeshLandmarks::Curve> MeshLandmarks::*curves, const std::vector<int>& partners,
  Pair pair)
{
  if (!(source.*curves).empty() && !(target.*curves).empty())
  {
    return pair(source, target, partners);
  }
  std::vector<std::vector<int>> paths;
  for (const MeshLandmarks::Curve& curve : source.*curves)
  {
    paths.push_back(curve.points);
  }
  const std::vector<int> sourceIndexOf = partnersIn(target, source);
  for (const MeshLandmarks::Curve& curve : target.*curves)
  {
    paths.emplace_back();
    for (const int point : curve.points)
    {
      paths.back().push_back(sourceIndexOf[point]);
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
  file.closedPaths = pathsOf(source, target, &MeshLandmarks::closedCurves, partners, pairCurves);
  file.openPaths = pathsOf(source, target, &MeshLandmarks::openCurves, partners, pairOpenCurves);
  return file;
}

LandmarkFile landmarkFileOf(const MeshLandmarks& landmarks)
{
  LandmarkFile file;
  file.fileName = landmarks.fileName;
  for (const MeshLandmarks::Point& point : landmarks.points)
  {
    file.landmarks.push_back(
      {point.label, pointLocation(point.position), pointLocation(point.position)});
  }
  for (const MeshLandmarks::ClosedCurve& curve : landmarks.closedCurves)
  {
    file.closedPaths.push_back(curve.points);
  }
  for (const MeshLandmarks::OpenCurve& curve : landmarks.openCurves)
  {
    file.openPaths.push_back(curve.points);
  }
  return file;
}

MeshLandmarks meshLandmarksOf(
  const LandmarkFile& file, Side side, const TriangleMesh* mesh, const std::string& meshName)
{
  MeshLandmarks landmarks;
  landmarks.fileName = file.fileName + " (" + sideName(side) + ")";
  const std::vector<SurfacePoint> placed =
    mesh ? resolveLandmarks(file, side, *mesh, meshName) : std::vector<SurfacePoint>();
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    const Landmark& landmark = file.landmarks[i];
    const LandmarkLocation& location = landmark.on(side);
    if (!mesh && location.kind != LandmarkLocation::Kind::Point)
    {
      fail(landmarks.fileName, "landmark " + inQuotes(landmark.name),
        std::string("is given as a ") +
          (location.kind == LandmarkLocation::Kind::Vertex ? "vertex" : "face") +
          " of the mesh, so it can only be placed with the mesh: give " + meshName);
    }
    const Eigen::Vector3d at = mesh ? position(*mesh, placed[i]) : location.point;
    landmarks.points.push_back({landmark.name, at, "landmark " + inQuotes(landmark.name)});
  }
  for (std::size_t c = 0; c < file.closedPaths.size(); ++c)
  {
    landmarks.closedCurves.push_back({file.closedPaths[c], "closed path " + std::to_string(c)});
  }
  for (std::size_t c = 0; c < file.openPaths.size(); ++c)
  {
    landmarks.openCurves.push_back({file.openPaths[c], "open path " + std::to_string(c)});
  }
  return landmarks;
}

namespace
{
using NameList = std::vector<std::string>;

/// Names in a message: the first ten, and how many more.
std::string shownNames(const NameList& names)
{
  constexpr std::size_t shownAtMost = 10;
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < shownAtMost; ++i)
  {
    text += (i ? ", " : "") + inQuotes(names[i]);
  }
  if (names.size() > shownAtMost)
  {
    text += " and " + std::to_string(names.size() - shownAtMost) + " more";
  }
  return text;
}

NameList pathNames(const LandmarkFile& file, const std::vector<int>& path)
{
  NameList names;
  for (const int index : path)
  {
    names.push_back(file.landmarks[index].name);
  }
  return names;
}

bool sameCycleOfNames(const NameList& a, const NameList& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return a.size() == b.size();
  }
  const auto start = std::find(b.begin(), b.end(), a.front());
  const std::size_t offset = static_cast<std::size_t>(start - b.begin());
  for (std::size_t k = 0; start != b.end() && k < a.size(); ++k)
  {
    if (a[k] != b[(offset + k) % b.size()])
    {
      return false;
    }
  }
  return start != b.end();
}

/// A target's open paths, when it draws any, must be the template's: the
/// same names in the same order, as many.
void requireTemplateOpenPaths(
  const LandmarkFile& templateFile, const std::vector<NameList>& paths, const std::string& target)
{
  std::vector<NameList> expected;
  for (const std::vector<int>& path : templateFile.openPaths)
  {
    expected.push_back(pathNames(templateFile, path));
  }
  for (const NameList& path : paths)
  {
    if (std::find(expected.begin(), expected.end(), path) == expected.end())
    {
      fail(target, "",
        "the open path (" + shownNames(path) + ") is none of " + templateFile.fileName +
          "'s (the template's): a target's open paths, if it gives any, are the template's");
    }
  }
  if (!paths.empty() && paths.size() != expected.size())
  {
    fail(target, "",
      "gives " + std::to_string(paths.size()) + " open paths, the template " +
        templateFile.fileName + " " + std::to_string(expected.size()));
  }
}

/// A target's closed paths, when it draws any, must be the template's.
void requireTemplatePaths(
  const LandmarkFile& templateFile, const std::vector<NameList>& paths, const std::string& target)
{
  std::vector<NameList> expected;
  for (const std::vector<int>& path : templateFile.closedPaths)
  {
    expected.push_back(pathNames(templateFile, path));
  }
  for (const NameList& path : paths)
  {
    if (std::none_of(expected.begin(), expected.end(),
          [&](const NameList& other) { return sameCycleOfNames(path, other); }))
    {
      fail(target, "",
        "the closed path (" + shownNames(path) + ") is none of " + templateFile.fileName +
          "'s (the template's): a target's closed paths, if it gives any, are the template's");
    }
  }
  if (!paths.empty() && paths.size() != expected.size())
  {
    fail(target, "",
      "gives " + std::to_string(paths.size()) + " closed paths, the template " +
        templateFile.fileName + " " + std::to_string(expected.size()));
  }
}

/// The template's landmarks with their target locations from `targetOf`.
LandmarkFile withTargetLocations(const LandmarkFile& templateFile,
  const std::unordered_map<std::string, LandmarkLocation>& targetOf, const std::string& target)
{
  LandmarkFile pair = templateFile;
  pair.fileName = templateFile.fileName + " and " + target;
  NameList missing;
  for (Landmark& landmark : pair.landmarks)
  {
    const auto found = targetOf.find(landmark.name);
    if (found == targetOf.end())
    {
      missing.push_back(landmark.name);
      continue;
    }
    landmark.target = found->second;
  }
  if (!missing.empty())
  {
    fail(target, "",
      "has no landmark" + std::string(missing.size() == 1 ? " " : "s ") + shownNames(missing) +
        " of the template " + templateFile.fileName +
        ": each target gives every template landmark");
  }
  NameList extra;
  for (const auto& [name, location] : targetOf)
  {
    if (templateFile.indexOf(name) < 0)
    {
      extra.push_back(name);
    }
  }
  std::sort(extra.begin(), extra.end());
  if (!extra.empty())
  {
    fail(target, "",
      "has landmarks the template " + templateFile.fileName + " lacks: " + shownNames(extra));
  }
  return pair;
}
} // namespace

LandmarkFile pairWithTemplate(const LandmarkFile& templateFile, const LandmarkFile& target)
{
  std::unordered_map<std::string, LandmarkLocation> targetOf;
  for (const Landmark& landmark : target.landmarks)
  {
    const int index = templateFile.indexOf(landmark.name);
    if (index >= 0 && !sameLocation(landmark.source, templateFile.landmarks[index].source))
    {
      fail(target.fileName, "landmark " + inQuotes(landmark.name),
        "its source location is not the template's in " + templateFile.fileName +
          ": a target's landmark file, if it gives the source side, gives the template's");
    }
    targetOf.emplace(landmark.name, landmark.target);
  }
  std::vector<NameList> paths;
  for (const std::vector<int>& path : target.closedPaths)
  {
    paths.push_back(pathNames(target, path));
  }
  requireTemplatePaths(templateFile, paths, target.fileName);
  std::vector<NameList> openPaths;
  for (const std::vector<int>& path : target.openPaths)
  {
    openPaths.push_back(pathNames(target, path));
  }
  requireTemplateOpenPaths(templateFile, openPaths, target.fileName);
  return withTargetLocations(templateFile, targetOf, target.fileName);
}

LandmarkFile pairWithTemplate(const LandmarkFile& templateFile, const MeshLandmarks& target)
{
  std::unordered_map<std::string, LandmarkLocation> targetOf;
  for (const MeshLandmarks::Point& point : target.points)
  {
    targetOf.emplace(point.label, pointLocation(point.position));
  }
  const auto labelsOf = [&](const std::vector<MeshLandmarks::Curve>& curves)
  {
    std::vector<NameList> paths;
    for (const MeshLandmarks::Curve& curve : curves)
    {
      paths.emplace_back();
      for (const int point : curve.points)
      {
        paths.back().push_back(target.points[point].label);
      }
    }
    return paths;
  };
  requireTemplatePaths(templateFile, labelsOf(target.closedCurves), target.fileName);
  requireTemplateOpenPaths(templateFile, labelsOf(target.openCurves), target.fileName);
  return withTargetLocations(templateFile, targetOf, target.fileName);
}

LandmarkFile readLandmarkPair(const std::string& sourceFile, const std::string& targetFile)
{
  // One after the other: an error names the source's file before the target's.
  const MeshLandmarks source = readMeshLandmarks(sourceFile);
  return pairMeshLandmarks(source, readMeshLandmarks(targetFile));
}

} // namespace densecorr
