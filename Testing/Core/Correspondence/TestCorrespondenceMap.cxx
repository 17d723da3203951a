// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/ABF.h"
#include "densecorr/BoundaryTransfer.h"
#include "densecorr/CageDeformer.h"
#include "densecorr/CorrespondenceMap.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Landmarks.h"
#include "densecorr/PathCutter.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>
#include <utility>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

/// The affine embedding of the plane both sides of the synthetic pairs share:
/// piecewise-linear maps reproduce it exactly, and it keeps ratios of length
/// along straight lines, so the expected map is the identity in the plane.
Eigen::Vector3d embed(const Eigen::Vector2d& uv)
{
  Eigen::Matrix<double, 3, 2> A;
  A << 2.0, 0.5, 0.3, 1.0, 1.0, -0.7;
  return A * uv + Eigen::Vector3d(1.0, 2.0, 3.0);
}

/// The unit square as one aligned part: an n by n grid with interior points
/// moved at random by up to 0.15 grid steps, its own input mesh, landmarks
/// 0..3 at those of the corners (0,0), (1,0), (1,1), (0,1) listed in `corners`.
SegmentedMesh alignedSquare(int n, unsigned seed, const std::vector<int>& corners)
{
  const TriangleMesh grid = dt::grid(n, n, 1.0 / n);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-0.15 / n, 0.15 / n);
  SegmentedMesh mesh;
  mesh.planar = grid.points.leftCols<2>();
  for (int j = 1; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      mesh.planar.row(j * (n + 1) + i) += Eigen::RowVector2d(shift(random), shift(random));
    }
  }
  const int points = grid.vertexCount();
  mesh.position.resize(points, 3);
  for (int v = 0; v < points; ++v)
  {
    mesh.position.row(v) = embed(mesh.planar.row(v).transpose()).transpose();
  }
  mesh.triangles = grid.triangles;
  mesh.partOfTriangle = Indices::Zero(grid.triangleCount());
  mesh.inputTriangleOfTriangle =
    Indices::LinSpaced(grid.triangleCount(), 0, grid.triangleCount() - 1);
  mesh.inputTriangles = grid.triangles;
  mesh.inputTriangleOfPoint = Indices::Constant(points, -1);
  mesh.inputBarycentric = Points::Zero(points, 3);
  for (int f = grid.triangleCount() - 1; f >= 0; --f)
  {
    for (int k = 0; k < 3; ++k)
    {
      mesh.inputTriangleOfPoint[grid.triangles(f, k)] = f;
      mesh.inputBarycentric.row(grid.triangles(f, k)) = Eigen::RowVector3d::Unit(k);
    }
  }
  mesh.landmarkOfPoint = Indices::Constant(points, -1);
  const int cornerPoint[4] = {0, n, n * (n + 1) + n, n * (n + 1)};
  for (int corner : corners)
  {
    mesh.landmarkOfPoint[cornerPoint[corner]] = corner;
  }
  return mesh;
}

PartPairing pairOneToOne(int parts)
{
  PartPairing pairing;
  for (int p = 0; p < parts; ++p)
  {
    pairing.targetOfSource.push_back(p);
    pairing.sourceOfTarget.push_back(p);
  }
  return pairing;
}

double diagonal(const Points& points)
{
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

/// What every image must satisfy: convex weights in both triangles, and the
/// point they give is the image.
void expectConsistentMap(const SegmentedMesh& to, const PointMap& map)
{
  const double tolerance = 1e-12 * diagonal(to.position);
  for (Eigen::Index v = 0; v < map.point.rows(); ++v)
  {
    if (map.rule[v] == MappingRule::Unmapped)
    {
      continue;
    }
    const int cut = map.cutTriangle[v];
    const int input = map.inputTriangle[v];
    ASSERT_EQ(input, to.inputTriangleOfTriangle[cut]);
    ASSERT_GE(map.cutBarycentric.row(v).minCoeff(), 0.0);
    ASSERT_GE(map.inputBarycentric.row(v).minCoeff(), 0.0);
    ASSERT_NEAR(map.cutBarycentric.row(v).sum(), 1.0, 1e-14);
    ASSERT_NEAR(map.inputBarycentric.row(v).sum(), 1.0, 1e-14);
    Eigen::RowVector3d fromCut = Eigen::RowVector3d::Zero();
    Eigen::RowVector3d fromInput = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      fromCut += map.cutBarycentric(v, k) * to.position.row(to.triangles(cut, k));
      fromInput += map.inputBarycentric(v, k) * to.position.row(to.inputTriangles(input, k));
    }
    ASSERT_LT((fromCut - map.point.row(v)).norm(), tolerance) << v;
    ASSERT_LT((fromInput - map.point.row(v)).norm(), tolerance) << v;
  }
}

/// Points on the boundary of an n by n grid.
int boundaryPointCount(int n)
{
  return 4 * n;
}

/// One part of a cut as a mesh of its own, points in order of first use.
struct PartMesh
{
  std::vector<int> global;
  Triangles F;
  Points V;
  Indices landmark;

  Points2 gather(const Points2& uv) const
  {
    Points2 local(V.rows(), 2);
    for (Eigen::Index v = 0; v < V.rows(); ++v)
    {
      local.row(v) = uv.row(global[v]);
    }
    return local;
  }
  void scatter(const Points2& local, Points2& uv) const
  {
    for (Eigen::Index v = 0; v < V.rows(); ++v)
    {
      uv.row(global[v]) = local.row(v);
    }
  }
};

PartMesh extractPart(const CutResult& cut, int p)
{
  PartMesh part;
  std::vector<int> local(cut.mesh.vertexCount(), -1);
  std::vector<Eigen::RowVector3i> faces;
  for (int f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    if (cut.partOfTriangle[f] != p)
    {
      continue;
    }
    Eigen::RowVector3i face;
    for (int k = 0; k < 3; ++k)
    {
      int& id = local[cut.mesh.triangles(f, k)];
      if (id < 0)
      {
        id = static_cast<int>(part.global.size());
        part.global.push_back(cut.mesh.triangles(f, k));
      }
      face[k] = id;
    }
    faces.push_back(face);
  }
  part.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t t = 0; t < faces.size(); ++t)
  {
    part.F.row(static_cast<Eigen::Index>(t)) = faces[t];
  }
  const auto n = static_cast<Eigen::Index>(part.global.size());
  part.V.resize(n, 3);
  part.landmark.resize(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    part.V.row(v) = cut.mesh.points.row(part.global[v]);
    part.landmark[v] = cut.landmarkOfPoint[part.global[v]];
  }
  return part;
}

/// Each part of the cut flattened on its own by ABF++; with the same cut on
/// both sides this is an aligned pair, otherwise only the boundary rule is
/// meaningful until stages 3 and 4 align the parts.
SegmentedMesh flattenedCut(const TriangleMesh& input, const CutResult& cut)
{
  SegmentedMesh mesh;
  mesh.position = cut.mesh.points;
  mesh.triangles = cut.mesh.triangles;
  mesh.partOfTriangle = cut.partOfTriangle;
  mesh.inputTriangleOfTriangle = cut.inputTriangleOfTriangle;
  mesh.inputTriangleOfPoint = cut.inputTriangle;
  mesh.inputBarycentric = cut.inputBarycentric;
  mesh.landmarkOfPoint = cut.landmarkOfPoint;
  mesh.inputTriangles = input.triangles;
  mesh.planar = Points2::Zero(cut.mesh.vertexCount(), 2);
  for (int p = 0; p < static_cast<int>(cut.parts.size()); ++p)
  {
    const PartMesh part = extractPart(cut, p);
    part.scatter(flattenABF(part.V, part.F).uv, mesh.planar);
  }
  return mesh;
}

struct CutSide
{
  TriangleMesh input;
  CutResult cut;
  SegmentedMesh aligned;
};

CutSide cutAndFlatten(
  const std::string& meshName, const std::string& landmarks, Side side, GeodesicMethod method)
{
  CutSide result;
  result.input = dt::cgalMesh(meshName);
  const auto file = readLandmarks(dt::testingDataPath(landmarks));
  CutOptions options;
  options.method = method;
  result.cut = cutAlongPaths(
    result.input, makeCutInput(file, side, result.input, meshName), options, meshName);
  result.aligned = flattenedCut(result.input, result.cut);
  return result;
}

PartPairing pairCuts(const CutResult& source, const CutResult& target)
{
  std::vector<std::vector<int>> sourceSets, targetSets;
  for (const auto& part : source.parts)
  {
    sourceSets.push_back(part.landmarks);
  }
  for (const auto& part : target.parts)
  {
    targetSets.push_back(part.landmarks);
  }
  std::vector<std::string> names(source.landmarkOfPoint.maxCoeff() + 1, "landmark");
  return pairParts(sourceSets, targetSets, names);
}

/// Stages 3 and 4 on the source side: each part's boundary placed on its
/// partner's, then its interior landmarks moved onto the partner's, so that
/// the pair is aligned as the extractor expects. A pair that goes onto a
/// common disk moves the target part there too.
void alignSource(CutSide& source, CutSide& target, const PartPairing& pairing)
{
  for (int p = 0; p < static_cast<int>(source.cut.parts.size()); ++p)
  {
    const PartMesh moving = extractPart(source.cut, p);
    const PartMesh reference = extractPart(target.cut, pairing.targetOfSource[p]);
    Points2 referenceUV = reference.gather(target.aligned.planar);
    const Points2 movingUV = moving.gather(source.aligned.planar);
    const BoundaryTransferResult transfer =
      transferBoundary({reference.V, referenceUV, reference.F, reference.landmark},
        {moving.V, movingUV, moving.F, moving.landmark});
    if (transfer.referenceUV.rows() > 0)
    {
      referenceUV = transfer.referenceUV;
      reference.scatter(referenceUV, target.aligned.planar);
    }
    Points2 uv = transfer.uv;
    const Indices loop = diskBoundaryLoop(moving.F, static_cast<int>(moving.V.rows()));
    std::vector<int> landmarks;
    std::vector<Eigen::RowVector2d> targets;
    for (Eigen::Index v = 0; v < moving.V.rows(); ++v)
    {
      if (moving.landmark[v] < 0 || (loop.array() == v).any())
      {
        continue;
      }
      for (Eigen::Index w = 0; w < reference.V.rows(); ++w)
      {
        if (reference.landmark[w] == moving.landmark[v])
        {
          landmarks.push_back(static_cast<int>(v));
          targets.push_back(referenceUV.row(w));
        }
      }
    }
    if (!landmarks.empty())
    {
      Points2 destinations(static_cast<Eigen::Index>(targets.size()), 2);
      for (std::size_t i = 0; i < targets.size(); ++i)
      {
        destinations.row(static_cast<Eigen::Index>(i)) = targets[i];
      }
      // Stage 4's own tests judge its convergence; here it only has to align.
      uv = deformByCage(moving.F, uv, loop,
        Eigen::Map<const Indices>(landmarks.data(), static_cast<Eigen::Index>(landmarks.size())),
        destinations)
             .uv;
    }
    moving.scatter(uv, source.aligned.planar);
  }
}

/// Every landmark's image is its partner on the other side.
void expectLandmarksOnPartners(
  const CutResult& from, const PointMap& map, const CutResult& to, double scale)
{
  int checked = 0;
  for (int v = 0; v < from.mesh.vertexCount(); ++v)
  {
    for (int w = 0; w < to.mesh.vertexCount() && from.landmarkOfPoint[v] >= 0; ++w)
    {
      if (to.landmarkOfPoint[w] == from.landmarkOfPoint[v])
      {
        EXPECT_LT((map.point.row(v) - to.mesh.points.row(w)).norm(), 1e-9 * scale)
          << "landmark " << from.landmarkOfPoint[v];
        ++checked;
        break;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

/// The map is continuous across the cuts: all copies of a seam point have
/// the same image, up to round-off. Returns the number of seam points checked.
int expectSameImageForCopies(const CutResult& cut, const PointMap& map, double scale)
{
  std::map<int, std::vector<int>> copies;
  for (int v = 0; v < cut.mesh.vertexCount(); ++v)
  {
    copies[cut.uncutPoint[v]].push_back(v);
  }
  int seamPoints = 0;
  for (const auto& [uncut, points] : copies)
  {
    if (points.size() < 2)
    {
      continue;
    }
    ++seamPoints;
    for (int v : points)
    {
      EXPECT_EQ(map.rule[v], MappingRule::Boundary) << v;
      EXPECT_LT((map.point.row(v) - map.point.row(points[0])).norm(), 1e-9 * scale)
        << "copies " << points[0] << " and " << v << " of seam point " << uncut;
    }
  }
  return seamPoints;
}

std::string errorOf(const SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const CorrespondenceOptions& options = {})
{
  try
  {
    extractCorrespondence(source, target, pairing, options);
  }
  catch (const Error& error)
  {
    return error.what();
  }
  return "";
}
} // namespace

TEST(CorrespondenceMap, DifferentTriangulationsOfOneRegionMapByTheIdentity)
{
  // Different resolutions and jitter: only the region and its landmarks agree.
  const SegmentedMesh source = alignedSquare(10, 1, {0, 1, 2, 3});
  const SegmentedMesh target = alignedSquare(7, 2, {0, 1, 2, 3});
  const Correspondence map = extractCorrespondence(source, target, pairOneToOne(1));
  const double scale = diagonal(source.position);
  for (const auto& [from, forward] :
    {std::pair{&source, &map.sourceToTarget}, std::pair{&target, &map.targetToSource}})
  {
    for (Eigen::Index v = 0; v < from->position.rows(); ++v)
    {
      ASSERT_LT((forward->point.row(v) - from->position.row(v)).norm(), 1e-9 * scale) << v;
    }
    EXPECT_EQ(forward->closestCount, 0);
    EXPECT_EQ(forward->maxOutsideDistance, 0.0);
  }
  expectConsistentMap(target, map.sourceToTarget);
  expectConsistentMap(source, map.targetToSource);
  EXPECT_EQ(map.sourceToTarget.boundaryCount, boundaryPointCount(10));
  EXPECT_EQ(map.sourceToTarget.locatedCount, 11 * 11 - boundaryPointCount(10));
  EXPECT_EQ(map.targetToSource.boundaryCount, boundaryPointCount(7));
  // Landmarks land exactly on their partners.
  EXPECT_EQ(map.sourceToTarget.point.row(10 * 11 + 10), target.position.row(7 * 8 + 7));
}

TEST(CorrespondenceMap, SingleBoundaryLandmarkMakesTheWholeLoopOneArc)
{
  const SegmentedMesh source = alignedSquare(9, 3, {2});
  const SegmentedMesh target = alignedSquare(12, 4, {2});
  const Correspondence map = extractCorrespondence(source, target, pairOneToOne(1));
  const double scale = diagonal(source.position);
  for (Eigen::Index v = 0; v < source.position.rows(); ++v)
  {
    ASSERT_LT((map.sourceToTarget.point.row(v) - source.position.row(v)).norm(), 1e-9 * scale) << v;
  }
  for (Eigen::Index v = 0; v < target.position.rows(); ++v)
  {
    ASSERT_LT((map.targetToSource.point.row(v) - target.position.row(v)).norm(), 1e-9 * scale) << v;
  }
  EXPECT_EQ(map.sourceToTarget.boundaryCount, boundaryPointCount(9));
}

TEST(CorrespondenceMap, PointsNoTriangleUsesHaveNoImage)
{
  SegmentedMesh source = alignedSquare(4, 13, {0, 1, 2, 3});
  const SegmentedMesh target = alignedSquare(5, 14, {0, 1, 2, 3});
  // A stray point, as an input mesh may have: in no triangle, no part.
  const Eigen::Index stray = source.planar.rows();
  source.planar.conservativeResize(stray + 1, Eigen::NoChange);
  source.planar.row(stray) << 0.5, 0.5;
  source.position.conservativeResize(stray + 1, Eigen::NoChange);
  source.position.row(stray) << 7.0, 7.0, 7.0;
  source.inputTriangleOfPoint.conservativeResize(stray + 1);
  source.inputTriangleOfPoint[stray] = -1;
  source.inputBarycentric.conservativeResize(stray + 1, Eigen::NoChange);
  source.inputBarycentric.row(stray).setZero();
  source.landmarkOfPoint.conservativeResize(stray + 1);
  source.landmarkOfPoint[stray] = -1;
  const PointMap map = extractCorrespondence(source, target, pairOneToOne(1)).sourceToTarget;
  EXPECT_EQ(map.rule[stray], MappingRule::Unmapped);
  EXPECT_EQ(map.cutTriangle[stray], -1);
  EXPECT_EQ(map.inputTriangle[stray], -1);
  EXPECT_EQ(map.inputBarycentric.row(stray), Eigen::RowVector3d::Zero());
  EXPECT_EQ(map.point.row(stray), Eigen::RowVector3d::Zero());
  EXPECT_EQ(map.locatedCount + map.boundaryCount, stray);
}

TEST(CorrespondenceMap, PointsOutsideByRoundOffGoToTheClosestTriangle)
{
  SegmentedMesh source = alignedSquare(8, 5, {0, 1, 2, 3});
  const SegmentedMesh target = alignedSquare(8, 6, {0, 1, 2, 3});
  // An interior point pushed just across the boundary y = 0.
  const int point = 9 + 3;
  source.planar.row(point) << 0.4, -1e-9;
  const Correspondence map = extractCorrespondence(source, target, pairOneToOne(1));
  const PointMap& forward = map.sourceToTarget;
  EXPECT_EQ(forward.rule[point], MappingRule::Closest);
  EXPECT_EQ(forward.closestCount, 1);
  EXPECT_NEAR(forward.maxOutsideDistance, 1e-9 / std::sqrt(2.0), 1e-15);
  EXPECT_LT(
    (forward.point.row(point) - embed(Eigen::Vector2d(0.4, 0.0)).transpose()).norm(), 1e-12);
  expectConsistentMap(target, forward);

  CorrespondenceOptions strict;
  strict.outsideTolerance = 1e-10;
  const std::string message = errorOf(source, target, pairOneToOne(1), strict);
  EXPECT_NE(message.find("source part 0: point 12"), std::string::npos) << message;
  EXPECT_NE(message.find("not aligned"), std::string::npos) << message;
}

TEST(CorrespondenceMap, CornerLocatedInAnUnrelatedInputTriangleIsProjected)
{
  const SegmentedMesh source = alignedSquare(6, 7, {0, 1, 2, 3});
  SegmentedMesh target = alignedSquare(6, 8, {0, 1, 2, 3});
  // Point 8 said to lie at the centre of a triangle that does not hold it:
  // weights cannot be carried by point id, so the image is projected.
  target.inputTriangleOfPoint[8] = 40;
  target.inputBarycentric.row(8) = Eigen::RowVector3d::Constant(1.0 / 3.0);
  const Correspondence map = extractCorrespondence(source, target, pairOneToOne(1));
  expectConsistentMap(target, map.sourceToTarget);
  const double scale = diagonal(source.position);
  for (Eigen::Index v = 0; v < source.position.rows(); ++v)
  {
    ASSERT_LT((map.sourceToTarget.point.row(v) - source.position.row(v)).norm(), 1e-9 * scale);
  }
}

TEST(CorrespondenceMap, ContinuousAcrossTheCutsOfSphereCowAndGenusTwo)
{
  // Source and target are cut differently (smooth against edge geodesics, or
  // cow against bull), so the seams' points differ: their images agree only
  // if the boundary rule is the same from both sides of each cut. The
  // flattenings are not aligned, so interior points are not checked.
  struct Case
  {
    const char* source;
    const char* target;
    const char* landmarks;
  };
  for (const Case& pair : {Case{"sphere", "sphere", "sphere.landmarks.json"},
         Case{"cow", "bull", "cow_bull.landmarks.json"},
         Case{"eight", "eight", "eight.landmarks.json"}})
  {
    SCOPED_TRACE(pair.source);
    const CutSide source =
      cutAndFlatten(pair.source, pair.landmarks, Side::Source, GeodesicMethod::Smooth);
    const CutSide target =
      cutAndFlatten(pair.target, pair.landmarks, Side::Target, GeodesicMethod::EdgeDijkstra);
    CorrespondenceOptions options;
    options.outsideTolerance = std::numeric_limits<double>::infinity();
    const Correspondence map = extractCorrespondence(
      source.aligned, target.aligned, pairCuts(source.cut, target.cut), options);
    expectConsistentMap(target.aligned, map.sourceToTarget);
    expectConsistentMap(source.aligned, map.targetToSource);
    EXPECT_GT(
      expectSameImageForCopies(source.cut, map.sourceToTarget, diagonal(target.input.points)), 10);
    EXPECT_GT(
      expectSameImageForCopies(target.cut, map.targetToSource, diagonal(source.input.points)), 10);
    // Boundary landmarks land exactly on their partners.
    for (int v = 0; v < source.cut.mesh.vertexCount(); ++v)
    {
      const int landmark = source.cut.landmarkOfPoint[v];
      if (landmark < 0 || map.sourceToTarget.rule[v] != MappingRule::Boundary)
      {
        continue;
      }
      for (int w = 0; w < target.cut.mesh.vertexCount(); ++w)
      {
        if (target.cut.landmarkOfPoint[w] == landmark)
        {
          EXPECT_EQ(map.sourceToTarget.point.row(v), target.cut.mesh.points.row(w));
          break;
        }
      }
    }
  }
}

TEST(CorrespondenceMap, CowAndBullAlignedByStagesThreeAndFourMapOntoEachOther)
{
  CutSide cow =
    cutAndFlatten("cow", "cow_bull.landmarks.json", Side::Source, GeodesicMethod::Smooth);
  CutSide bull =
    cutAndFlatten("bull", "cow_bull.landmarks.json", Side::Target, GeodesicMethod::Smooth);
  const PartPairing pairing = pairCuts(cow.cut, bull.cut);
  alignSource(cow, bull, pairing);
  // The default outside tolerance holds: the parts are aligned.
  const Correspondence map = extractCorrespondence(cow.aligned, bull.aligned, pairing);
  const double cowSize = diagonal(cow.input.points);
  const double bullSize = diagonal(bull.input.points);
  expectConsistentMap(bull.aligned, map.sourceToTarget);
  expectConsistentMap(cow.aligned, map.targetToSource);
  EXPECT_GT(expectSameImageForCopies(cow.cut, map.sourceToTarget, bullSize), 10);
  EXPECT_GT(expectSameImageForCopies(bull.cut, map.targetToSource, cowSize), 10);
  // Boundary landmarks by the arc rule, interior ones (muzzle, tail) onto
  // their partners, also on the pair whose folded bull flattening sent it
  // onto a common disk.
  expectLandmarksOnPartners(cow.cut, map.sourceToTarget, bull.cut, bullSize);
  expectLandmarksOnPartners(bull.cut, map.targetToSource, cow.cut, cowSize);
  for (const auto& [forward, points] : {std::pair{&map.sourceToTarget, cow.cut.mesh.vertexCount()},
         std::pair{&map.targetToSource, bull.cut.mesh.vertexCount()}})
  {
    EXPECT_EQ(forward->locatedCount + forward->landmarkCount + forward->closestCount +
        forward->boundaryCount,
      points);
    EXPECT_EQ(forward->landmarkCount, 2); // muzzle and tail
    EXPECT_LT(forward->closestCount, points / 100);
  }
}

TEST(CorrespondenceMap, SameCutOnBothSidesIsTheIdentity)
{
  // The genus-two eight in four parts, whose flattenings do not fold.
  const CutSide side =
    cutAndFlatten("eight", "eight.landmarks.json", Side::Source, GeodesicMethod::Smooth);
  const Correspondence map = extractCorrespondence(
    side.aligned, side.aligned, pairOneToOne(static_cast<int>(side.cut.parts.size())));
  const double scale = diagonal(side.input.points);
  for (int v = 0; v < side.cut.mesh.vertexCount(); ++v)
  {
    ASSERT_LT((map.sourceToTarget.point.row(v) - side.cut.mesh.points.row(v)).norm(), 1e-9 * scale)
      << v;
  }
  expectConsistentMap(side.aligned, map.sourceToTarget);
  EXPECT_EQ(map.sourceToTarget.closestCount, 0);
  EXPECT_EQ(map.sourceToTarget.locatedCount + map.sourceToTarget.landmarkCount +
      map.sourceToTarget.boundaryCount,
    side.cut.mesh.vertexCount());
}

TEST(CorrespondenceMap, ErrorsNameThePartAndTheProblem)
{
  const SegmentedMesh square = alignedSquare(6, 9, {0, 1, 2, 3});
  const auto expectError = [](const std::string& message, const std::string& part)
  { EXPECT_NE(message.find(part), std::string::npos) << message; };

  PartPairing wrong = pairOneToOne(2);
  expectError(errorOf(square, square, wrong), "pairing does not match");

  // Target moved away in the plane: nothing is aligned.
  SegmentedMesh shifted = square;
  shifted.planar.col(0).array() += 5.0;
  expectError(errorOf(square, shifted, pairOneToOne(1)), "source part 0: point");

  // Landmarks in another order: the arcs have no partners.
  const SegmentedMesh ordered = alignedSquare(6, 10, {0, 1, 2});
  SegmentedMesh reordered = alignedSquare(6, 11, {0, 1, 2});
  std::swap(reordered.landmarkOfPoint[6], reordered.landmarkOfPoint[6 * 7 + 6]);
  CorrespondenceOptions named;
  named.landmarkNames = {"a", "b", "c"};
  const std::string message = errorOf(ordered, reordered, pairOneToOne(1), named);
  expectError(message, "source part 0: its boundary arc from landmark '");
  expectError(message, "has no counterpart on the boundary of target part 0 (whose arcs are");
  expectError(message, " 'a'->'c'");

  // An annulus is no disk.
  SegmentedMesh annulus = square;
  std::vector<int> kept;
  for (int f = 0; f < annulus.triangles.rows(); ++f)
  {
    const double x = annulus.planar.row(annulus.triangles(f, 0)).x();
    const double y = annulus.planar.row(annulus.triangles(f, 0)).y();
    if (!(x > 0.3 && x < 0.6 && y > 0.3 && y < 0.6))
    {
      kept.push_back(f);
    }
  }
  annulus.triangles = annulus.triangles(kept, Eigen::all).eval();
  annulus.partOfTriangle = Indices::Zero(static_cast<Eigen::Index>(kept.size()));
  annulus.inputTriangleOfTriangle = annulus.inputTriangleOfTriangle(kept).eval();
  expectError(errorOf(square, annulus, pairOneToOne(1)), "target part 0:");

  // Two parts that share points were never cut apart.
  SegmentedMesh uncut = square;
  uncut.partOfTriangle.tail(10).setOnes();
  expectError(errorOf(uncut, uncut, pairOneToOne(2)), "share point");

  // No landmark on the boundary: nothing ties it to its partner.
  const SegmentedMesh unmarked = alignedSquare(6, 12, {});
  expectError(errorOf(unmarked, unmarked, pairOneToOne(1)), "source part 0: no landmark");

  SegmentedMesh short_ = square;
  short_.landmarkOfPoint.conservativeResize(3);
  expectError(errorOf(short_, square, pairOneToOne(1)), "source mesh: the point arrays");
}
