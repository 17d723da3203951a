// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/AutomaticSlits.h"

#include "densecorr/GeodesicPath.h"
#include "densecorr/Geometry.h"
#include "densecorr/HalfedgeTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace densecorr
{

namespace
{
/// One part of the flattened mesh, as the rule looks at it.
struct SlitPart
{
  TriangleMesh mesh;
  HalfedgeTopology topology;
  /// Local vertex of each landmark with a point in the part: those on its
  /// boundary, and the interior ones with their area scale.
  std::map<int, int> boundaryLandmarks;
  std::map<int, int> interiorLandmarks;
  std::map<int, double> areaScale;
  /// Landmarks no slit into the part may start at: those one starts at
  /// already, and those its boundary passes twice (the start of a slit, a
  /// landmark along one, a corner of a cut graph), where another could go
  /// either way round and the other mesh need not go the same way.
  std::set<int> barredStarts;
  std::unique_ptr<GeodesicPathFinder> finder;

  double distance(int from, int to) const
  {
    return finder->find(from, to, GeodesicMethod::Smooth).length;
  }
};

/// The planar over 3-D area of the triangles round each vertex of `mesh`,
/// over the same ratio for the whole mesh; not finite where the geometry
/// is degenerate or unfinished, which says nothing about shrinking.
std::vector<double> vertexAreaScales(const TriangleMesh& mesh, const Points2& uv)
{
  std::vector<double> planar(mesh.vertexCount(), 0.0);
  std::vector<double> surface(mesh.vertexCount(), 0.0);
  double planarTotal = 0.0;
  double surfaceTotal = 0.0;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const double flat = std::abs(signedArea(mesh.triangles, uv, f));
    const double area = triangleArea(mesh.points, mesh.triangles, f);
    planarTotal += flat;
    surfaceTotal += area;
    for (int k = 0; k < 3; ++k)
    {
      planar[mesh.triangles(f, k)] += flat;
      surface[mesh.triangles(f, k)] += area;
    }
  }
  const double mean = planarTotal / surfaceTotal;
  std::vector<double> scales(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    scales[v] = planar[v] / surface[v] / mean;
  }
  return scales;
}

/// vertexAreaScales at each interior landmark of `part`, where finite.
void measureAreaScales(const Points2& uv, SlitPart& part)
{
  const std::vector<double> scales = vertexAreaScales(part.mesh, uv);
  for (const auto& [landmark, v] : part.interiorLandmarks)
  {
    if (std::isfinite(scales[v]))
    {
      part.areaScale[landmark] = scales[v];
    }
  }
}

SlitPart slitPart(const SegmentedMesh& flattened, const PartIndex& index)
{
  SlitPart part;
  part.mesh.points = index.gather(flattened.position);
  part.mesh.triangles = index.triangles;
  part.topology = HalfedgeTopology(part.mesh.triangles, part.mesh.vertexCount());
  const HalfedgeTopology& topology = part.topology;
  for (int v = 0; v < part.mesh.vertexCount(); ++v)
  {
    const int landmark = flattened.landmarkOfPoint[index.globalPoint[v]];
    if (landmark < 0)
    {
      continue;
    }
    if (!topology.isBoundaryVertex(v))
    {
      part.interiorLandmarks[landmark] = v;
    }
    else if (!part.boundaryLandmarks.emplace(landmark, v).second)
    {
      part.barredStarts.insert(landmark);
    }
  }
  measureAreaScales(index.gather(flattened.planar), part);
  return part;
}

struct Candidate
{
  double areaScale;
  int landmark;
  int part;
  bool operator<(const Candidate& other) const
  {
    return std::make_pair(areaScale, landmark) < std::make_pair(other.areaScale, other.landmark);
  }
};

/// Where a slit into `part` may start: the part's landmarks on the file's
/// paths and the tips of its slits so far, each at most once, since two
/// slits from one landmark into one part could leave it in another order
/// on the other mesh.
std::map<int, int> startsOf(const SlitPart& part, const std::vector<AutomaticSlit>& slits,
  const std::vector<bool>& onPathInFile)
{
  std::map<int, int> starts;
  for (const auto& entry : part.boundaryLandmarks)
  {
    // A landmark on the mesh's own rim is on no path: no slit starts there.
    if (onPathInFile[entry.first] && !part.barredStarts.count(entry.first))
    {
      starts.insert(entry);
    }
  }
  for (const AutomaticSlit& slit : slits)
  {
    const auto tip = part.interiorLandmarks.find(slit.path.back());
    if (tip != part.interiorLandmarks.end() && !part.barredStarts.count(tip->first))
    {
      starts.insert(*tip);
    }
  }
  return starts;
}

/// Why the shrunk landmark of `candidate` gets no slit.
std::string unreachedTip(const LandmarkFile& landmarks, const Candidate& candidate)
{
  std::ostringstream text;
  text << "no automatic slit to '" << landmarks.landmarks[candidate.landmark].name
       << "' (area scale " << candidate.areaScale << ", part " << candidate.part
       << "): no landmark of its part's boundary can start one (each starts at most one, and "
          "none on the mesh's own rim or twice on the boundary); add a landmark on the path "
          "near it, or an open path to it in the landmark file";
  return text.str();
}

/// The landmark the slit to `tip` starts at: the closest of `starts` (-1
/// when no distance is finite).
int closestStart(const SlitPart& part, int tip, const std::map<int, int>& starts)
{
  int best = -1;
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& [landmark, v] : starts)
  {
    const double d = part.distance(part.interiorLandmarks.at(tip), v);
    if (d < shortest)
    {
      shortest = d;
      best = landmark;
    }
  }
  return best;
}

/// The slit from `start` to `tip` through the free interior landmarks that
/// lie along the way, nearest the start first.
std::vector<int> slitPath(const SlitPart& part, int start, int tip,
  const std::map<int, int>& starts, const std::vector<bool>& onPath, double tolerance)
{
  const int s = starts.at(start);
  const int t = part.interiorLandmarks.at(tip);
  const double direct = part.distance(t, s);
  const auto point = [&](int v) -> Eigen::Vector3d { return part.mesh.points.row(v); };
  std::vector<std::pair<double, int>> along;
  for (const auto& [landmark, v] : part.interiorLandmarks)
  {
    if (landmark == tip || onPath[landmark] ||
      (point(v) - point(s)).norm() + (point(v) - point(t)).norm() > (1.0 + tolerance) * direct)
    {
      continue;
    }
    const double fromStart = part.distance(s, v);
    if (fromStart + part.distance(v, t) <= (1.0 + tolerance) * direct)
    {
      along.emplace_back(fromStart, landmark);
    }
  }
  std::sort(along.begin(), along.end());
  std::vector<int> path{start};
  for (const auto& entry : along)
  {
    path.push_back(entry.second);
  }
  path.push_back(tip);
  return path;
}
} // namespace

std::vector<AutomaticSlit> automaticSlits(const SegmentedMesh& flattened,
  const LandmarkFile& landmarks, const SlitOptions& options, std::vector<std::string>* unreached)
{
  const auto indices = indexParts(flattened, "the flattened mesh");
  std::vector<SlitPart> parts;
  std::vector<Candidate> candidates;
  for (const auto& index : indices)
  {
    parts.push_back(slitPart(flattened, index));
    for (const auto& [landmark, scale] : parts.back().areaScale)
    {
      if (scale < options.areaScale)
      {
        candidates.push_back({scale, landmark, static_cast<int>(parts.size()) - 1});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  const std::vector<bool> onPathInFile = landmarks.boundaryLandmarks();
  std::vector<bool> onPath = onPathInFile;
  std::vector<AutomaticSlit> slits;
  for (const Candidate& candidate : candidates)
  {
    SlitPart& part = parts[candidate.part];
    if (onPath[candidate.landmark])
    {
      continue;
    }
    if (!part.finder)
    {
      part.finder = std::make_unique<GeodesicPathFinder>(part.mesh, part.topology);
    }
    const std::map<int, int> starts = startsOf(part, slits, onPathInFile);
    const int start = starts.empty() ? -1 : closestStart(part, candidate.landmark, starts);
    if (start < 0)
    {
      if (unreached)
      {
        unreached->push_back(unreachedTip(landmarks, candidate));
      }
      continue;
    }
    part.barredStarts.insert(start);
    AutomaticSlit slit{
      slitPath(part, start, candidate.landmark, starts, onPath, options.alongTolerance),
      candidate.areaScale};
    for (const int landmark : slit.path)
    {
      onPath[landmark] = true;
    }
    slits.push_back(std::move(slit));
  }
  return slits;
}

LandmarkFile withSlits(const LandmarkFile& landmarks, const std::vector<AutomaticSlit>& slits)
{
  LandmarkFile result = landmarks;
  for (const AutomaticSlit& slit : slits)
  {
    result.openPaths.push_back(slit.path);
  }
  return result;
}

namespace
{
/// The vertices joined to `seed` by edges between vertices that `inside`
/// holds, each marked in `seen`.
std::vector<int> regionOf(int seed, const std::vector<std::vector<int>>& neighbours,
  const std::vector<bool>& inside, std::vector<bool>& seen)
{
  std::vector<int> region{seed};
  seen[seed] = true;
  for (std::size_t k = 0; k < region.size(); ++k)
  {
    for (const int w : neighbours[region[k]])
    {
      if (inside[w] && !seen[w])
      {
        seen[w] = true;
        region.push_back(w);
      }
    }
  }
  return region;
}
} // namespace

std::vector<UnlabelledTip> unlabelledTips(
  const SegmentedMesh& flattened, const PartIndex& part, double areaScale)
{
  TriangleMesh mesh;
  mesh.points = part.gather(flattened.position);
  mesh.triangles = part.triangles;
  const std::vector<double> scales = vertexAreaScales(mesh, part.gather(flattened.planar));
  const auto neighbours = vertexNeighbours(mesh.triangles, mesh.vertexCount());
  std::vector<bool> shrunk(scales.size());
  for (std::size_t v = 0; v < scales.size(); ++v)
  {
    shrunk[v] = std::isfinite(scales[v]) && scales[v] < areaScale;
  }
  std::vector<bool> seen(scales.size(), false);
  std::vector<UnlabelledTip> tips;
  for (std::size_t v = 0; v < scales.size(); ++v)
  {
    if (!shrunk[v] || seen[v])
    {
      continue;
    }
    const std::vector<int> region = regionOf(static_cast<int>(v), neighbours, shrunk, seen);
    const bool labelled = std::any_of(region.begin(), region.end(),
      [&](int w) { return flattened.landmarkOfPoint[part.globalPoint[w]] >= 0; });
    if (labelled)
    {
      continue;
    }
    const int tip = *std::min_element(
      region.begin(), region.end(), [&](int a, int b) { return scales[a] < scales[b]; });
    tips.push_back({flattened.originalPoint[part.globalPoint[tip]], scales[tip]});
  }
  std::sort(tips.begin(), tips.end(),
    [](const UnlabelledTip& a, const UnlabelledTip& b) { return a.areaScale < b.areaScale; });
  return tips;
}

std::string describeUnlabelledTips(const std::vector<UnlabelledTip>& tips, const std::string& side)
{
  if (tips.empty())
  {
    return {};
  }
  constexpr std::size_t named = 6;
  std::ostringstream text;
  text << side << " points";
  for (std::size_t k = 0; k < std::min(tips.size(), named); ++k)
  {
    text << (k ? ", " : " ");
    if (tips[k].inputPoint >= 0)
    {
      text << tips[k].inputPoint;
    }
    else
    {
      text << "(one the cut made)";
    }
    text << " (area scale " << tips[k].areaScale << ")";
  }
  if (tips.size() > named)
  {
    text << " and " << tips.size() - named << " more";
  }
  return text.str();
}

namespace
{
/// The slits' landmark names, "'a' 'b'; 'c' 'd'".
std::string slitNames(const LandmarkFile& landmarks, const std::vector<AutomaticSlit>& slits)
{
  std::ostringstream text;
  for (std::size_t s = 0; s < slits.size(); ++s)
  {
    text << (s ? "; " : "");
    for (std::size_t k = 0; k < slits[s].path.size(); ++k)
    {
      text << (k ? " '" : "'") << landmarks.landmarks[slits[s].path[k]].name << "'";
    }
    text << " (area scale " << slits[s].tipAreaScale << ")";
  }
  return text.str();
}
} // namespace

std::string describeSlits(const LandmarkFile& landmarks, const std::vector<AutomaticSlit>& slits)
{
  if (slits.empty())
  {
    return {};
  }
  return "added " + std::to_string(slits.size()) + " open path" + (slits.size() == 1 ? "" : "s") +
    " (slits) to landmarks that their parts' flattening shrinks to nothing, so that the " +
    "protrusions they end flatten as strips: " + slitNames(landmarks, slits) +
    ". Copy them into the landmark file's open_paths to keep them, or turn automatic slits off";
}

std::vector<AutomaticSlit> slitsThatCut(const LandmarkFile& landmarks,
  const std::vector<AutomaticSlit>& planned,
  const std::function<void(const LandmarkFile&)>& cutBoth, std::vector<std::string>& warnings)
{
  // A mesh that cannot be cut even without the slits is no slit's fault.
  cutBoth(landmarks);
  std::vector<AutomaticSlit> kept;
  for (const AutomaticSlit& slit : planned)
  {
    kept.push_back(slit);
    try
    {
      cutBoth(withSlits(landmarks, kept));
    }
    catch (const Error& error)
    {
      kept.pop_back();
      warnings.push_back("left out the automatic slit " + slitNames(landmarks, {slit}) +
        ", which could not be cut: " + error.what());
    }
  }
  return kept;
}

} // namespace densecorr
