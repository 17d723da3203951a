// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/BoundaryTransfer.h"

#include "densecorr/AngleReconstruction.h"
#include "densecorr/ConvexCombination.h"
#include "densecorr/Geometry.h"
#include "densecorr/PartBoundary.h"
#include "densecorr/PlanarLocator.h"

#include "FoldRepair.h"
#include "OpenedBoundary.h"
#include "Untangling.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
/// How far round its folds the pinned solve is relaxed before the common
/// disk takes over: folds that need more are not local.
constexpr int localRepairRings = 8;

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

/// Per vertex, how many triangles use it and the last of them.
struct VertexTriangles
{
  std::vector<int> count;
  std::vector<int> last;
};

VertexTriangles vertexTriangles(const FlatPart& part)
{
  VertexTriangles incidence{
    std::vector<int>(part.uv.rows(), 0), std::vector<int>(part.uv.rows(), -1)};
  for (int f = 0; f < part.triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++incidence.count[part.triangles(f, k)];
      incidence.last[part.triangles(f, k)] = f;
    }
  }
  return incidence;
}

/// Whether triangle f's corners are p, v and n.
bool isEar(const FlatPart& part, int f, int p, int v, int n)
{
  bool ear = true;
  for (int k = 0; k < 3; ++k)
  {
    const int corner = part.triangles(f, k);
    ear = ear && (corner == v || corner == p || corner == n);
  }
  return ear;
}

/// Where the tip v of the ear p, v, n goes, pinned at zp, zv, zn; none when
/// the ear stays (see liftFoldedEars).
std::optional<Eigen::RowVector2d> liftedTip(const FlatPart& moving, int p, int v, int n,
  const Eigen::RowVector2d& zp, const Eigen::RowVector2d& zv, const Eigen::RowVector2d& zn)
{
  // The ear in 3-D: position s along its chord and height h off it.
  const Eigen::RowVector3d chord3 = moving.positions.row(n) - moving.positions.row(p);
  const double length3 = chord3.norm();
  if (!(length3 > 0.0))
  {
    return std::nullopt;
  }
  const Eigen::RowVector3d tip3 = moving.positions.row(v) - moving.positions.row(p);
  const double height3 = (tip3 - (tip3.dot(chord3) / (length3 * length3)) * chord3).norm();
  // The pinned ear: the triangle runs p, v, n counter-clockwise (the boundary
  // has the triangles on its left), so a sound ear has its tip to the right
  // of the chord p -> n, that is a positive cross product (v - p) x (n - p).
  const Eigen::RowVector2d chord = zn - zp;
  const double length = chord.norm();
  if (!(length > 0.0))
  {
    return std::nullopt;
  }
  const double outwards = cross(zv - zp, chord) / length; // right of the chord
  const double ownHeight = height3 * length / length3;
  if (outwards >= 0.1 * ownHeight || !(ownHeight > 0.0))
  {
    return std::nullopt;
  }
  const double along = std::clamp((zv - zp).dot(chord) / (length * length), 0.05, 0.95);
  const Eigen::RowVector2d right(chord.y() / length, -chord.x() / length);
  return Eigen::RowVector2d(zp + along * chord + ownHeight * right);
}

/// Lifts the ears that the pinned boundary flattens or folds. An ear is a
/// triangle whose three corners are consecutive boundary vertices p, v, n:
/// with all three pinned, neither the interior solve nor the repair can move
/// it, and where the reference boundary runs straight or turns inwards under
/// it (a sliver at the edge of the moving part, a nearly straight stretch of
/// the reference) its pinned area is zero or negative. Its tip v (never a
/// landmark) is moved off the reference boundary, outwards across the chord
/// p-n, to the height the ear has in 3-D relative to its chord, keeping its
/// position along the chord: the ear then has its own shape, and v lies
/// within a sliver's height of the reference boundary (the extraction
/// places it by the closest point). Ears whose pinned height is at least a
/// tenth of their own stay on the boundary. Returns the tips moved.
int liftFoldedEars(const FlatPart& moving, const PartBoundary& boundary, Points2& pinnedUV)
{
  const int size = boundary.size();
  if (size < 4)
  {
    return 0;
  }
  const VertexTriangles incidence = vertexTriangles(moving);
  int lifted = 0;
  for (int i = 0; i < size; ++i)
  {
    const int previous = i == 0 ? size - 1 : i - 1;
    const int following = boundary.next(i);
    const int v = boundary.loop[i];
    if (boundary.landmark[i] >= 0 || incidence.count[v] != 1)
    {
      continue;
    }
    const int p = boundary.loop[previous];
    const int n = boundary.loop[following];
    if (!isEar(moving, incidence.last[v], p, v, n))
    {
      continue;
    }
    const auto tip =
      liftedTip(moving, p, v, n, pinnedUV.row(previous), pinnedUV.row(i), pinnedUV.row(following));
    if (tip)
    {
      pinnedUV.row(i) = *tip;
      ++lifted;
    }
  }
  return lifted;
}

/// Whether each vertex of the part is pinned.
std::vector<bool> pinnedMask(const FlatPart& part, const Indices& pinned)
{
  std::vector<bool> isPinned(part.uv.rows(), false);
  for (Eigen::Index i = 0; i < pinned.size(); ++i)
  {
    isPinned[pinned[i]] = true;
  }
  return isPinned;
}

/// Where each vertex of the moving boundary goes on the reference boundary
/// drawn at `referenceUV`: boundary landmarks on their partners, the vertices
/// between at the same fraction of their arc's 3-D length.
Points2 pinnedOnReference(
  const PartBoundary& referenceBoundary, const Points2& referenceUV, const PartBoundary& moving)
{
  Points2 pinnedUV(moving.size(), 2);
  for (int i = 0; i < moving.size(); ++i)
  {
    const int a = moving.landmark[moving.arcStart[i]];
    const int b = moving.landmark[moving.arcEnd(moving.arcStart[i])];
    const auto at =
      pointAtRatio(referenceBoundary, referenceBoundary.findArc(a, b), moving.ratio[i]);
    const Eigen::RowVector2d from = referenceUV.row(referenceBoundary.loop[at.position]);
    const Eigen::RowVector2d to =
      referenceUV.row(referenceBoundary.loop[referenceBoundary.next(at.position)]);
    pinnedUV.row(i) = (1.0 - at.t) * from + at.t * to;
  }
  return pinnedUV;
}

/// The reference part mapped onto a disk of its flattening's area and centre,
/// its boundary round the circle at the spacing it has in the flattening, its
/// interior by convex combinations (convexCombinationMap): a convex boundary
/// on which any part with the same boundary correspondence lies unfolded.
Points2 commonDisk(const FlatPart& reference, const PartBoundary& boundary)
{
  const double area = totalSignedArea(reference.triangles, reference.uv);
  Eigen::VectorXd arcLength(boundary.size() + 1);
  arcLength[0] = 0.0;
  Eigen::RowVector2d centre = Eigen::RowVector2d::Zero();
  for (int i = 0; i < boundary.size(); ++i)
  {
    const Eigen::RowVector2d here = reference.uv.row(boundary.loop[i]);
    arcLength[i + 1] =
      arcLength[i] + (reference.uv.row(boundary.loop[boundary.next(i)]) - here).norm();
    centre += here / static_cast<double>(boundary.size());
  }
  const double radius = std::sqrt(std::abs(area) / pi);
  Points2 circle(boundary.size(), 2);
  for (int i = 0; i < boundary.size(); ++i)
  {
    const double angle = 2.0 * pi * arcLength[i] / arcLength[boundary.size()];
    circle.row(i) = centre + radius * Eigen::RowVector2d(std::cos(angle), std::sin(angle));
  }
  return convexCombinationMap(reference.positions, reference.triangles, boundary.loop, circle);
}

/// Both parts on the reference's common disk: the moving boundary placed on
/// it as on the reference's flattening, the interior by convex combinations.
BoundaryTransferResult onCommonDisk(const FlatPart& reference,
  const PartBoundary& referenceBoundary, const FlatPart& moving, const PartBoundary& movingBoundary)
{
  BoundaryTransferResult result;
  result.boundaryVertices = movingBoundary.size();
  result.referenceUV = commonDisk(reference, referenceBoundary);
  Points2 pinnedUV = pinnedOnReference(referenceBoundary, result.referenceUV, movingBoundary);
  result.liftedEars = liftFoldedEars(moving, movingBoundary, pinnedUV);
  const Indices& pinned = movingBoundary.loop;
  result.uv = convexCombinationMap(moving.positions, moving.triangles, pinned, pinnedUV);
  result.flipped = countFlipped(moving.triangles, result.uv);
  if (result.flipped > 0)
  {
    // Only ears and triangles along one chord of the circle can be flat.
    result.repairedVertices =
      repairFolds(moving.triangles, result.uv, pinnedMask(moving, pinned), localRepairRings);
    result.flipped = countFlipped(moving.triangles, result.uv);
  }
  return result;
}

/// The metric that triangle f of a flattening pulls back from its 3-D
/// triangle: a planar step d inside it has 3-D length sqrt(d^T G d).
Eigen::Matrix2d pulledBackMetric(
  const Points& positions, const Points2& uv, const Triangles& F, int f)
{
  const Eigen::Matrix<double, 3, 2> jacobian = surfaceJacobian(positions, uv, F, f);
  return jacobian.transpose() * jacobian;
}

/// The share of a fold-free pair's composedDistortion (an untangled part,
/// or both on an opened boundary) below which a common disk is taken
/// instead. Smaller differences are within what the measure
/// and the truth disagree on: on the sagittal quadruped (ground truth), the
/// untangled part measured 1.5% less and mapped 2% worse. Where a
/// protrusion without a landmark shrinks to nothing in both flattenings
/// (the bull's horns cut round the hooves), the disk measured 0.61-0.63 of
/// the untangled part, and the round trip agreed.
constexpr double clearlyLessDistorted = 0.75;

/// How far the map from the moving part to the reference through their
/// shared plane is from an isometry up to scale: the area-weighted mean over
/// the moving triangles of (log s1)^2 + (log s2)^2, s1 and s2 the map's
/// singular values over the square root of the parts' area ratio. The same
/// for the map and its inverse, and kept finite where a flattening shrinks
/// a protrusion to nothing (singular values clamped to 1e-6 .. 1e6).
double composedDistortion(const FlatPart& moving, const Points2& movingUV,
  const FlatPart& reference, const Points2& referenceUV)
{
  const PlanarLocator locator(referenceUV, reference.triangles);
  const double areaRatio = surfaceArea(reference.positions, reference.triangles) /
    surfaceArea(moving.positions, moving.triangles);
  double weighted = 0.0;
  double total = 0.0;
  for (int f = 0; f < moving.triangles.rows(); ++f)
  {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centre += movingUV.row(moving.triangles(f, k)).transpose() / 3.0;
    }
    const int t = locator.locate(centre).triangle;
    // The squared singular values: the eigenvalues of Gm^-1 Gr.
    const Eigen::Matrix2d squared =
      pulledBackMetric(moving.positions, movingUV, moving.triangles, f).inverse() *
      pulledBackMetric(reference.positions, referenceUV, reference.triangles, t) / areaRatio;
    const double half = 0.5 * squared.trace();
    const double root = std::sqrt(std::max(half * half - squared.determinant(), 0.0));
    double logs = 0.0;
    for (const double value : {half + root, half - root})
    {
      const double clamped = std::isfinite(value) ? std::clamp(value, 1e-12, 1e12) : 1e12;
      logs += 0.25 * std::log(clamped) * std::log(clamped);
    }
    const double area = triangleArea(moving.positions, moving.triangles, f);
    weighted += area * logs;
    total += area;
  }
  return weighted / total;
}

/// The interior solved anew with the boundary pinned, from the angles of
/// the part's own flattening, then relaxed where it folds.
Points2 resolvedInterior(const FlatPart& moving, const Indices& pinned, const Points2& pinnedUV,
  BoundaryTransferResult& result)
{
  Points flat = Points::Zero(moving.uv.rows(), 3);
  flat.leftCols<2>() = moving.uv;
  Points2 uv =
    reconstructFromAngles(moving.triangles, cornerAngles(flat, moving.triangles), pinned, pinnedUV);
  result.flippedBeforeRepair = countFlipped(moving.triangles, uv);
  if (result.flippedBeforeRepair > 0)
  {
    result.repairedVertices =
      repairFolds(moving.triangles, uv, pinnedMask(moving, pinned), localRepairRings);
  }
  return uv;
}

/// resolvedInterior, untangled where folds remain (the pinned boundary a
/// simple polygon); result.flipped and result.untangled say how it ended.
Points2 unfoldedInterior(const FlatPart& part, const Indices& pinned, const Points2& pinnedUV,
  BoundaryTransferResult& result)
{
  Points2 uv = resolvedInterior(part, pinned, pinnedUV, result);
  result.flipped = countFlipped(part.triangles, uv);
  if (result.flipped > 0)
  {
    result.flipped = untangle(part.triangles, part.uv, pinnedMask(part, pinned), uv);
    result.untangled = result.flipped == 0;
  }
  return uv;
}

/// Both parts solved anew inside the reference's boundary placed at
/// `boundaryUV` and the moving one's at `pinnedUV` (unfoldedInterior);
/// none where either folds.
std::optional<BoundaryTransferResult> solvedInside(const FlatPart& reference,
  const PartBoundary& referenceBoundary, const Points2& boundaryUV, const FlatPart& moving,
  const PartBoundary& movingBoundary, Points2 pinnedUV)
{
  BoundaryTransferResult onReference;
  Points2 referenceUV =
    unfoldedInterior(reference, referenceBoundary.loop, boundaryUV, onReference);
  if (onReference.flipped > 0)
  {
    return std::nullopt;
  }
  BoundaryTransferResult result;
  result.boundaryVertices = movingBoundary.size();
  result.liftedEars = liftFoldedEars(moving, movingBoundary, pinnedUV);
  result.uv = unfoldedInterior(moving, movingBoundary.loop, pinnedUV, result);
  if (result.flipped > 0)
  {
    return std::nullopt;
  }
  result.referenceUV = std::move(referenceUV);
  return result;
}

/// The step in which the reference's flattened boundary is turned towards
/// a circle when it laps over itself (openedPolygon), fine enough to keep
/// most of its shape: the quadruped's slit legs came apart at 1/16, a slit
/// hand's fingers at 1/8, and Homer's part that holds both hands and feet,
/// every finger slit, at 5/8; 1 is close to the common disk's circle.
constexpr double openingStep = 1.0 / 16.0;

/// Both parts placed anew on the reference's flattened boundary opened
/// into a simple polygon (openedPolygon, the least multiple of openingStep
/// that leaves it and the moving boundary on it simple), each interior
/// solved from its own flattening's angles and unfolded (solvedInside);
/// where that folds, on the boundary opened all the way (Homer's part
/// folded at 5/8 and came out fold-free at 1, where the steps between cost
/// 3 s more for a map no better). None where neither is fold-free.
std::optional<BoundaryTransferResult> onOpenedBoundary(const FlatPart& reference,
  const PartBoundary& referenceBoundary, const FlatPart& moving, const PartBoundary& movingBoundary)
{
  const Points2 own = reference.uv(referenceBoundary.loop, Eigen::all);
  Points2 referenceUV = reference.uv;
  for (double share = openingStep; share <= 1.0; share += openingStep)
  {
    const Points2 opened = openedPolygon(own, share);
    if (!isSimplePolygon(opened))
    {
      continue;
    }
    referenceUV(referenceBoundary.loop, Eigen::all) = opened;
    Points2 pinnedUV = pinnedOnReference(referenceBoundary, referenceUV, movingBoundary);
    if (!isSimplePolygon(pinnedUV))
    {
      continue;
    }
    if (auto placed = solvedInside(
          reference, referenceBoundary, opened, moving, movingBoundary, std::move(pinnedUV)))
    {
      placed->openedBoundary = true;
      return placed;
    }
    share = share < 1.0 ? 1.0 - openingStep : 1.0;
  }
  return std::nullopt;
}

/// Why the common disk should replace `kept`, or CommonDisk::No: where the
/// kept transfer's pinned boundary laps over itself, unless the disk folds
/// more; where both are fold-free (the kept one untangled or opened), only
/// if the disk's map between the parts is clearly less distorted; otherwise
/// if it folds less. `referenceFlipped`: the folds of the reference's own
/// flattening, which an opened boundary replaces by a fold-free one.
CommonDisk commonDiskInstead(const FlatPart& reference, const FlatPart& moving,
  const BoundaryTransferResult& kept, int referenceFlipped, const BoundaryTransferResult& onDisk,
  bool keptSimple)
{
  const Points2& keptReference = kept.openedBoundary ? kept.referenceUV : reference.uv;
  const int keptFlipped = kept.flipped + (kept.openedBoundary ? 0 : referenceFlipped);
  const int diskFlipped = onDisk.flipped + countFlipped(reference.triangles, onDisk.referenceUV);
  if (!keptSimple)
  {
    return diskFlipped <= keptFlipped ? CommonDisk::LappingBoundary : CommonDisk::No;
  }
  if (keptFlipped == 0 && diskFlipped == 0)
  {
    const bool lessDistorted =
      composedDistortion(moving, onDisk.uv, reference, onDisk.referenceUV) <
      clearlyLessDistorted * composedDistortion(moving, kept.uv, reference, keptReference);
    return lessDistorted ? CommonDisk::LessDistorted : CommonDisk::No;
  }
  return diskFlipped < keptFlipped ? CommonDisk::Folded : CommonDisk::No;
}
} // namespace

std::string describeCommonDisk(CommonDisk why)
{
  // Each cause names what the user can change: a landmark at a tip is what
  // lets a slit open the protrusion that nearly always is behind it.
  const std::string tip = "; a landmark at the tip of each protrusion (a horn, a finger), on both "
                          "meshes, lets an automatic slit open it";
  switch (why)
  {
    case CommonDisk::Folded:
      return "aligned on the reference's boundary, the part folds where neither the repair nor "
             "the untangling undoes it, or the reference's own flattening folds" +
        tip;
    case CommonDisk::LappingBoundary:
      return "the reference's flattened boundary laps over itself (slit protrusions that "
             "overlap in its flattening) and no opening of it left both parts fold-free";
    case CommonDisk::LessDistorted:
      return "the disk's map between the parts is clearly less distorted than their own "
             "flattenings aligned, as where both flattenings shrink a protrusion without a "
             "landmark to nothing" +
        tip;
    case CommonDisk::No:
      break;
  }
  return {};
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
  const Indices& pinned = movingBoundary.loop;
  Points2 pinnedUV = pinnedOnReference(referenceBoundary, reference.uv, movingBoundary);
  result.boundaryVertices = movingBoundary.size();
  result.liftedEars = liftFoldedEars(moving, movingBoundary, pinnedUV);

  // The interior solved anew from the part's own angles keeps its shape best;
  // where that folds beyond local repair it is untangled. A boundary that
  // laps over itself, as a slit hand's flattened fingers can, bounds no
  // one-to-one map: even without folds the part would lie over itself, and
  // the extraction could not tell which layer a point is on; both parts are
  // then placed anew on the reference's boundary opened until it is simple.
  // Where folds remain, the reference's own flattening folds, or no opening
  // serves, both parts go onto a common disk, where convex combinations
  // cannot fold; a fold-free pair goes there only where the disk distorts
  // the map between the parts clearly less.
  const int referenceFlipped = countFlipped(reference.triangles, reference.uv);
  bool simple = isSimplePolygon(pinnedUV);
  if (referenceFlipped == 0 && simple)
  {
    result.uv = unfoldedInterior(moving, pinned, pinnedUV, result);
  }
  else
  {
    result.uv = resolvedInterior(moving, pinned, pinnedUV, result);
    result.flipped = countFlipped(moving.triangles, result.uv);
  }
  if (!simple && referenceFlipped == 0)
  {
    if (auto opened = onOpenedBoundary(reference, referenceBoundary, moving, movingBoundary))
    {
      opened->flippedBeforeRepair = result.flippedBeforeRepair;
      result = std::move(*opened);
      simple = true;
    }
  }
  if (result.flipped > 0 || referenceFlipped > 0 || !simple || result.untangled ||
    result.openedBoundary)
  {
    BoundaryTransferResult onDisk =
      onCommonDisk(reference, referenceBoundary, moving, movingBoundary);
    onDisk.flippedBeforeRepair = result.flippedBeforeRepair;
    const CommonDisk why =
      commonDiskInstead(reference, moving, result, referenceFlipped, onDisk, simple);
    if (why != CommonDisk::No)
    {
      result = std::move(onDisk);
      result.commonDisk = why;
    }
  }
  return result;
}

} // namespace densecorr
