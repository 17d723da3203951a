// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/CorrespondenceMap.h"

#include "densecorr/ClosestPoint.h"
#include "densecorr/PartBoundary.h"
#include "densecorr/PlanarLocator.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace densecorr
{

namespace
{
/// Names for messages: "source part 2", "landmark 'nose'".
struct Naming
{
  const char* side;
  const std::vector<std::string>& landmarks;

  std::string part(int p) const { return std::string(side) + " part " + std::to_string(p); }
  std::string landmark(int l) const
  {
    return l >= 0 && l < static_cast<int>(landmarks.size()) ? "'" + landmarks[l] + "'"
                                                            : std::to_string(l);
  }
};

[[noreturn]] void fail(const Naming& naming, const std::string& what)
{
  throw Error(std::string(naming.side) + " mesh: " + what);
}

void require(bool condition, const Naming& naming, const std::string& what)
{
  if (!condition)
  {
    fail(naming, what);
  }
}

template <typename Derived>
bool allIn(const Eigen::DenseBase<Derived>& values, int end)
{
  return values.size() == 0 || (values.minCoeff() >= 0 && values.maxCoeff() < end);
}

void validate(const SegmentedMesh& mesh, const Naming& naming)
{
  const auto points = mesh.planar.rows();
  const auto triangles = mesh.triangles.rows();
  require(mesh.position.rows() == points && mesh.inputTriangleOfPoint.size() == points &&
      mesh.inputBarycentric.rows() == points && mesh.landmarkOfPoint.size() == points,
    naming, "the point arrays do not all have one entry per point");
  require(
    mesh.partOfTriangle.size() == triangles && mesh.inputTriangleOfTriangle.size() == triangles,
    naming, "the cell arrays do not all have one entry per triangle");
  require(triangles > 0, naming, "it has no triangles");
  require(mesh.planar.allFinite() && mesh.position.allFinite() && mesh.inputBarycentric.allFinite(),
    naming, "a planar or 3-D position or an input weight is not finite");
  const int pointCount = static_cast<int>(points);
  const int inputCount = static_cast<int>(mesh.inputTriangles.rows());
  require(allIn(mesh.triangles, pointCount), naming, "a triangle uses a point that does not exist");
  require(mesh.partOfTriangle.minCoeff() >= 0, naming, "a PartId is negative");
  require(allIn(mesh.inputTriangles, pointCount), naming,
    "an input triangle uses a point beyond the cut mesh's points");
  require(allIn(mesh.inputTriangleOfTriangle, inputCount), naming,
    "a triangle's InputCellId is not a triangle of the input mesh");
  for (Eigen::Index f = 0; f < triangles; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int cell = mesh.inputTriangleOfPoint[mesh.triangles(f, k)];
      // Not require(): its message would be made for each of 6M corners at 1M.
      if (cell < 0 || cell >= inputCount)
      {
        fail(naming,
          "the InputCellId of point " + std::to_string(mesh.triangles(f, k)) +
            " is not a triangle of the input mesh");
      }
    }
  }
}

/// A boundary arc: from one landmark to the next along the loop.
struct Arc
{
  int from = -1;
  int to = -1;
  /// Loop position of the starting landmark.
  int start = 0;
  /// 3-D length from the start to each position of the arc, its end included:
  /// along[k] at loop position start + k.
  std::vector<double> along;

  double length() const { return along.back(); }
  int edges() const { return static_cast<int>(along.size()) - 1; }
};

/// One part of one side, with what mapping to and from it needs.
struct Part
{
  /// Global point and triangle of each local one.
  std::vector<int> points;
  std::vector<int> triangles;
  PartBoundary boundary;
  std::vector<Arc> arcs;
  /// Per loop position: its arc, its ratio of arc length, and the global
  /// triangle holding the boundary edge from it to the next position.
  std::vector<int> arcOfPosition;
  std::vector<double> ratioOfPosition;
  std::vector<int> edgeTriangle;
  /// Per local point: its loop position, -1 inside.
  std::vector<int> positionOfPoint;
  /// Per landmark in the part: a global triangle holding it, and its corner there.
  std::unordered_map<int, std::pair<int, int>> landmarkCorner;
  std::optional<PlanarLocator> locator;

  bool empty() const { return triangles.empty(); }
};

/// The arcs of the loop, cut at its landmarks; a loop with a single landmark
/// is one arc from it back to it. The ratios are summed edge by edge from the
/// arc's start, as pointAtRatio does, so that both agree to the last bit.
void splitArcs(Part& part)
{
  const PartBoundary& boundary = part.boundary;
  const int size = boundary.size();
  int first = 0;
  while (boundary.landmark[first] < 0)
  {
    ++first;
  }
  part.arcOfPosition.assign(size, -1);
  part.ratioOfPosition.assign(size, 0.0);
  int start = first;
  do
  {
    Arc arc;
    arc.from = boundary.landmark[start];
    arc.start = start;
    arc.along.push_back(0.0);
    int position = start;
    do
    {
      arc.along.push_back(arc.along.back() + boundary.edgeLength[position]);
      position = boundary.next(position);
    } while (boundary.landmark[position] < 0);
    arc.to = boundary.landmark[position];
    for (int k = 0, p = start; k < arc.edges(); ++k, p = boundary.next(p))
    {
      part.arcOfPosition[p] = static_cast<int>(part.arcs.size());
      part.ratioOfPosition[p] = arc.length() > 0.0 ? arc.along[k] / arc.length() : 0.0;
    }
    part.arcs.push_back(std::move(arc));
    start = position;
  } while (start != first);
}

/// The rule of pointAtRatio in O(log) by bisection: the first edge whose end
/// lies beyond the wanted length, or the arc's final landmark.
BoundaryPoint pointOnArc(const Part& part, const Arc& arc, double ratio)
{
  const double wanted = std::clamp(ratio, 0.0, 1.0) * arc.length();
  const auto beyond = std::upper_bound(arc.along.begin() + 1, arc.along.end(), wanted);
  const int k = static_cast<int>(beyond - (arc.along.begin() + 1));
  if (k == arc.edges())
  {
    return {(arc.start + k) % part.boundary.size(), 0.0};
  }
  const int position = (arc.start + k) % part.boundary.size();
  const double t = (wanted - arc.along[k]) / part.boundary.edgeLength[position];
  return {position, std::clamp(t, 0.0, 1.0)};
}

/// The part's triangles in local point ids, numbering its points in order
/// of first use; `local` maps global points to local ones (-1 while unseen).
Triangles localTriangles(const SegmentedMesh& mesh, Part& part, std::vector<int>& local)
{
  const auto count = static_cast<Eigen::Index>(part.triangles.size());
  Triangles F(count, 3);
  for (Eigen::Index t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& id = local[mesh.triangles(part.triangles[t], k)];
      if (id < 0)
      {
        id = static_cast<int>(part.points.size());
        part.points.push_back(mesh.triangles(part.triangles[t], k));
        const int landmark = mesh.landmarkOfPoint[part.points.back()];
        if (landmark >= 0)
        {
          part.landmarkCorner.emplace(landmark, std::pair{part.triangles[t], k});
        }
      }
      F(t, k) = id;
    }
  }
  return F;
}

/// Each point's loop position and each boundary edge's triangle.
void indexBoundary(Part& part, const Triangles& F)
{
  part.positionOfPoint.assign(part.points.size(), -1);
  for (int p = 0; p < part.boundary.size(); ++p)
  {
    part.positionOfPoint[part.boundary.loop[p]] = p;
  }
  // The loop runs with the triangles on its left, so each boundary edge is
  // the half-edge tail -> head of exactly one triangle.
  part.edgeTriangle.assign(part.boundary.size(), -1);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int position = part.positionOfPoint[F(t, k)];
      if (position >= 0 && part.boundary.loop[part.boundary.next(position)] == F(t, (k + 1) % 3))
      {
        part.edgeTriangle[position] = part.triangles[t];
      }
    }
  }
}

Part makePart(const SegmentedMesh& mesh, std::vector<int> triangles, int partIndex,
  const Naming& naming, std::vector<int>& local)
{
  Part part;
  part.triangles = std::move(triangles);
  const Triangles F = localTriangles(mesh, part, local);
  const auto n = static_cast<Eigen::Index>(part.points.size());
  Points V(n, 3);
  Points2 uv(n, 2);
  Indices landmarks(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    V.row(v) = mesh.position.row(part.points[v]);
    uv.row(v) = mesh.planar.row(part.points[v]);
    landmarks[v] = mesh.landmarkOfPoint[part.points[v]];
    local[part.points[v]] = -1;
  }
  try
  {
    part.boundary = partBoundary(V, F, landmarks);
  }
  catch (const Error& error)
  {
    throw Error(naming.part(partIndex) + ": " + error.what());
  }
  splitArcs(part);
  indexBoundary(part, F);
  part.locator.emplace(uv, F);
  return part;
}

std::vector<Part> splitParts(const SegmentedMesh& mesh, const Naming& naming)
{
  std::vector<std::vector<int>> trianglesOfPart(mesh.partOfTriangle.maxCoeff() + 1);
  std::vector<int> partOfPoint(mesh.planar.rows(), -1);
  for (int f = 0; f < mesh.triangles.rows(); ++f)
  {
    const int p = mesh.partOfTriangle[f];
    trianglesOfPart[p].push_back(f);
    for (int k = 0; k < 3; ++k)
    {
      int& owner = partOfPoint[mesh.triangles(f, k)];
      if (owner >= 0 && owner != p)
      {
        throw Error(naming.part(owner) + " and " + naming.part(p) + " share point " +
          std::to_string(mesh.triangles(f, k)) +
          ": parts must be cut apart (run the path cutter, vtkDCPathCutter)");
      }
      owner = p;
    }
  }
  std::vector<Part> parts;
  std::vector<int> local(mesh.planar.rows(), -1);
  for (int p = 0; p < static_cast<int>(trianglesOfPart.size()); ++p)
  {
    parts.push_back(trianglesOfPart[p].empty()
        ? Part{}
        : makePart(mesh, std::move(trianglesOfPart[p]), p, naming, local));
  }
  return parts;
}

/// The weights of an image in the input triangle holding its cut triangle.
Eigen::Vector3d inputWeights(const SegmentedMesh& mesh, int cutTriangle,
  const Eigen::Vector3d& weights, const Eigen::Vector3d& image)
{
  Eigen::Vector3i cornerTriangles;
  Eigen::Matrix3d cornerWeights;
  for (int k = 0; k < 3; ++k)
  {
    const int corner = mesh.triangles(cutTriangle, k);
    cornerTriangles[k] = mesh.inputTriangleOfPoint[corner];
    cornerWeights.row(k) = mesh.inputBarycentric.row(corner);
  }
  return carryToInputTriangle(mesh.inputTriangles, mesh.position,
    mesh.inputTriangleOfTriangle[cutTriangle], cornerTriangles, cornerWeights, weights, image);
}

/// Stores the image with weights `weights` in cut triangle `cutTriangle` of `to`.
void record(const SegmentedMesh& to, int point, int cutTriangle, const Eigen::Vector3d& weights,
  MappingRule rule, PointMap& map)
{
  Eigen::Vector3d image = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    image += weights[k] * to.position.row(to.triangles(cutTriangle, k)).transpose();
  }
  map.cutTriangle[point] = cutTriangle;
  map.cutBarycentric.row(point) = weights.transpose();
  map.point.row(point) = image.transpose();
  map.inputTriangle[point] = to.inputTriangleOfTriangle[cutTriangle];
  map.inputBarycentric.row(point) = inputWeights(to, cutTriangle, weights, image).transpose();
  map.rule[point] = rule;
}

/// For each arc of `part`, the partner's arc between the same landmarks.
std::vector<int> partnerArcs(const Part& part, int partIndex, const Part& partner, int partnerIndex,
  const Naming& naming, const Naming& partnerNaming)
{
  std::vector<int> result;
  for (const Arc& arc : part.arcs)
  {
    const auto match = std::find_if(partner.arcs.begin(), partner.arcs.end(),
      [&](const Arc& other) { return other.from == arc.from && other.to == arc.to; });
    if (match == partner.arcs.end())
    {
      std::ostringstream message;
      message << naming.part(partIndex) << ": its boundary arc from landmark "
              << naming.landmark(arc.from) << " to " << naming.landmark(arc.to)
              << " has no counterpart on the boundary of " << partnerNaming.part(partnerIndex)
              << " (whose arcs are";
      for (const Arc& other : partner.arcs)
      {
        message << " " << naming.landmark(other.from) << "->" << naming.landmark(other.to);
      }
      message << "): the two parts are not cut alike";
      throw Error(message.str());
    }
    result.push_back(static_cast<int>(match - partner.arcs.begin()));
  }
  return result;
}

struct Direction
{
  const SegmentedMesh& from;
  const std::vector<Part>& fromParts;
  const Naming& fromNaming;
  const SegmentedMesh& to;
  const std::vector<Part>& toParts;
  const Naming& toNaming;
  const std::vector<int>& partnerOf;
};

void mapBoundaryPoint(const Direction& direction, const Part& part, const Part& partner,
  const std::vector<int>& arcs, int localPoint, PointMap& map)
{
  const int position = part.positionOfPoint[localPoint];
  const int arc = part.arcOfPosition[position];
  const BoundaryPoint at =
    pointOnArc(partner, partner.arcs[arcs[arc]], part.ratioOfPosition[position]);
  const int cutTriangle = partner.edgeTriangle[at.position];
  const int tail = partner.points[partner.boundary.loop[at.position]];
  const int head = partner.points[partner.boundary.loop[partner.boundary.next(at.position)]];
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const int corner = direction.to.triangles(cutTriangle, k);
    weights[k] = corner == tail ? 1.0 - at.t : corner == head ? at.t : 0.0;
  }
  record(direction.to, part.points[localPoint], cutTriangle, weights, MappingRule::Boundary, map);
  ++map.boundaryCount;
}

/// An interior landmark maps onto its partner exactly, whatever the planar
/// positions: landmarks are the correspondences the user gave, and a fold in
/// the partner's flattening must not move them. False when the partner part
/// lacks the landmark.
bool mapInteriorLandmark(const Direction& direction, const Part& partner, int point, PointMap& map)
{
  const auto corner = partner.landmarkCorner.find(direction.from.landmarkOfPoint[point]);
  if (corner == partner.landmarkCorner.end())
  {
    return false;
  }
  const auto [cutTriangle, k] = corner->second;
  record(direction.to, point, cutTriangle, Eigen::Vector3d::Unit(k), MappingRule::Landmark, map);
  ++map.landmarkCount;
  return true;
}

void mapInteriorPoint(const Direction& direction, const Part& partner, int partIndex,
  int partnerIndex, int point, double tolerance, PointMap& map)
{
  const PlanarLocation location =
    partner.locator->locate(direction.from.planar.row(point).transpose());
  const int cutTriangle = partner.triangles[location.triangle];
  if (location.inside)
  {
    record(direction.to, point, cutTriangle, location.barycentric, MappingRule::Located, map);
    ++map.locatedCount;
    return;
  }
  const double outside = location.distance / std::max(partner.locator->diagonal(), 1e-300);
  if (outside > tolerance)
  {
    std::ostringstream message;
    message << direction.fromNaming.part(partIndex) << ": point " << point << " lies " << outside
            << " (relative to the part's size) outside its partner "
            << direction.toNaming.part(partnerIndex) << ", beyond the tolerance " << tolerance
            << ": the parts are not aligned in one plane frame; run the boundary transfer "
               "(vtkDCBoundaryTransfer) and the cage deformer (vtkDCCageDeformer) first";
    throw Error(message.str());
  }
  record(direction.to, point, cutTriangle, location.barycentric, MappingRule::Closest, map);
  ++map.closestCount;
  map.maxOutsideDistance = std::max(map.maxOutsideDistance, outside);
}

PointMap emptyMap(Eigen::Index points)
{
  PointMap map;
  map.cutTriangle = Indices::Constant(points, -1);
  map.cutBarycentric = Points::Zero(points, 3);
  map.inputTriangle = Indices::Constant(points, -1);
  map.inputBarycentric = Points::Zero(points, 3);
  map.point = Points::Zero(points, 3);
  map.rule.assign(points, MappingRule::Unmapped);
  return map;
}

PointMap mapSide(const Direction& direction, const CorrespondenceOptions& options,
  const std::function<void(int)>& partDone)
{
  PointMap map = emptyMap(direction.from.planar.rows());
  for (int p = 0; p < static_cast<int>(direction.fromParts.size()); ++p)
  {
    const Part& part = direction.fromParts[p];
    const int q = direction.partnerOf[p];
    if (part.empty())
    {
      continue;
    }
    const Part& partner = direction.toParts[q];
    if (partner.empty())
    {
      throw Error(direction.fromNaming.part(p) + ": its partner " + direction.toNaming.part(q) +
        " has no triangles");
    }
    const std::vector<int> arcs =
      partnerArcs(part, p, partner, q, direction.fromNaming, direction.toNaming);
    for (int v = 0; v < static_cast<int>(part.points.size()); ++v)
    {
      if (part.positionOfPoint[v] >= 0)
      {
        mapBoundaryPoint(direction, part, partner, arcs, v, map);
      }
      else if (!mapInteriorLandmark(direction, partner, part.points[v], map))
      {
        mapInteriorPoint(direction, partner, p, q, part.points[v], options.outsideTolerance, map);
      }
    }
    partDone(static_cast<int>(part.points.size()));
  }
  return map;
}

void checkPairing(const PartPairing& pairing, std::size_t sourceParts, std::size_t targetParts)
{
  const auto valid = [](const std::vector<int>& partners, std::size_t others)
  {
    return std::all_of(partners.begin(), partners.end(),
      [others](int q) { return q >= 0 && static_cast<std::size_t>(q) < others; });
  };
  if (pairing.targetOfSource.size() != sourceParts ||
    pairing.sourceOfTarget.size() != targetParts || !valid(pairing.targetOfSource, targetParts) ||
    !valid(pairing.sourceOfTarget, sourceParts))
  {
    throw Error("the part pairing does not match the parts: " + std::to_string(sourceParts) +
      " source and " + std::to_string(targetParts) +
      " target parts, each needs a partner (pair them with pairParts)");
  }
}

/// The input's own triangles round the hole patches of `to`: those with a
/// corner on a patch, as a mesh of their own (row i is triangle rim[i]).
TriangleMesh rimOfPatches(const SegmentedMesh& to, std::vector<int>& rim)
{
  const auto inputCount = static_cast<int>(to.inputTriangles.rows());
  std::vector<char> onPatch(static_cast<std::size_t>(to.inputTriangles.maxCoeff()) + 1, 0);
  for (int f = to.patchStart; f < inputCount; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      onPatch[to.inputTriangles(f, k)] = 1;
    }
  }
  for (int f = 0; f < to.patchStart; ++f)
  {
    const auto corners = to.inputTriangles.row(f);
    if (onPatch[corners[0]] || onPatch[corners[1]] || onPatch[corners[2]])
    {
      rim.push_back(f);
    }
  }
  TriangleMesh mesh{to.position, Triangles(static_cast<Eigen::Index>(rim.size()), 3)};
  for (std::size_t i = 0; i < rim.size(); ++i)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(i)) = to.inputTriangles.row(rim[i]);
  }
  return mesh;
}

/// Images on a hole patch of `to` moved to the closest point of the input's
/// own triangles round the patches: the map is of the input surfaces.
void keepOffPatches(const SegmentedMesh& to, PointMap& map)
{
  const bool anyOnPatch = to.patchStart >= 0 && (map.inputTriangle.array() >= to.patchStart).any();
  if (!anyOnPatch)
  {
    return;
  }
  std::vector<int> rim;
  // A patch closes a hole of the input, so it has a rim. One index instead
  // of a pass over the whole rim for each image: a patch can hold thousands.
  const ClosestPointIndex index(rimOfPatches(to, rim));
  const auto corner = [&](int f, int k) -> Eigen::Vector3d
  { return to.position.row(to.inputTriangles(f, k)).transpose(); };
  for (Eigen::Index p = 0; p < map.inputTriangle.size(); ++p)
  {
    if (map.inputTriangle[p] < to.patchStart)
    {
      continue;
    }
    const Eigen::Vector3d image = map.point.row(p).transpose();
    const int f = rim[index.closest(image).point.triangle];
    Eigen::Vector3d weights;
    // The point as the search through the rim computed it, not the weighted
    // sum of the corners, which rounds differently.
    const Eigen::Vector3d closest =
      closestPointOnTriangle(image, corner(f, 0), corner(f, 1), corner(f, 2), &weights);
    map.inputTriangle[p] = f;
    map.inputBarycentric.row(p) = weights.transpose();
    map.point.row(p) = closest.transpose();
    ++map.offPatchCount;
  }
}
std::vector<std::string> outsideWarnings(const Correspondence& map)
{
  std::vector<std::string> warnings;
  for (const auto& [side, points] :
    {std::pair{"source", &map.sourceToTarget}, std::pair{"target", &map.targetToSource}})
  {
    if (points->maxOutsideDistance > 1e-6)
    {
      std::ostringstream text;
      text << points->closestCount << " " << side
           << " points fell outside their partner parts, up to " << points->maxOutsideDistance
           << " of a part's size, and map to the closest triangle";
      warnings.push_back(text.str());
    }
  }
  return warnings;
}
} // namespace

Correspondence extractCorrespondence(const SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const CorrespondenceOptions& options)
{
  const Naming sourceNames{"source", options.landmarkNames};
  const Naming targetNames{"target", options.landmarkNames};
  validate(source, sourceNames);
  validate(target, targetNames);
  const std::vector<Part> sourceParts = splitParts(source, sourceNames);
  const std::vector<Part> targetParts = splitParts(target, targetNames);
  checkPairing(pairing, sourceParts.size(), targetParts.size());

  const double total = static_cast<double>(source.planar.rows() + target.planar.rows());
  double done = 0.0;
  const auto partDone = [&](int points)
  {
    done += points;
    if (options.progress)
    {
      options.progress(done / total);
    }
  };
  Correspondence result;
  result.sourceToTarget = mapSide(
    {source, sourceParts, sourceNames, target, targetParts, targetNames, pairing.targetOfSource},
    options, partDone);
  result.targetToSource = mapSide(
    {target, targetParts, targetNames, source, sourceParts, sourceNames, pairing.sourceOfTarget},
    options, partDone);
  keepOffPatches(target, result.sourceToTarget);
  keepOffPatches(source, result.targetToSource);
  result.warnings = outsideWarnings(result);
  return result;
}

} // namespace densecorr
