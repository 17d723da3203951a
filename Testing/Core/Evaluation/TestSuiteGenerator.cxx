// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"

#include "densecorr/ClosestPoint.h"
#include "densecorr/MeshValidation.h"
#include "densecorr/PathCutter.h"
#include "densecorr/SuiteGenerator.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <set>
#include <utility>

namespace
{
using densecorr::SuiteCase;

const std::vector<SuiteCase>& smallSuite()
{
  static const std::vector<SuiteCase> suite = densecorr::generateSuite(densecorr::SuiteSize::Small);
  return suite;
}

const SuiteCase& suiteCase(const std::string& name)
{
  const auto& suite = smallSuite();
  const auto found =
    std::find_if(suite.begin(), suite.end(), [&](const SuiteCase& c) { return c.name == name; });
  if (found == suite.end())
  {
    throw std::runtime_error("no suite case " + name);
  }
  return *found;
}

/// V - E + F, counted here rather than taken from validateMesh().
int eulerCharacteristic(const densecorr::TriangleMesh& mesh)
{
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = mesh.triangles(f, k);
      const int b = mesh.triangles(f, (k + 1) % 3);
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return mesh.vertexCount() - static_cast<int>(edges.size()) + mesh.triangleCount();
}

double sqrtArea(const densecorr::TriangleMesh& mesh)
{
  return std::sqrt(densecorr::surfaceArea(mesh));
}

/// The area of the target's part that is the true image of the source
/// triangles whose centroid is `inside`, over theirs: each triangle against
/// the one its corners' true images span.
double trueAreaRatio(const SuiteCase& c, const std::function<bool(const Eigen::Vector3d&)>& inside)
{
  double source = 0.0;
  double target = 0.0;
  for (int f = 0; f < c.source.triangleCount(); ++f)
  {
    Eigen::Matrix3d corners;
    Eigen::Matrix3d images;
    for (int k = 0; k < 3; ++k)
    {
      const int v = c.source.triangles(f, k);
      corners.col(k) = c.source.points.row(v).transpose();
      images.col(k) = densecorr::position(c.target, c.truth.truth[v]);
    }
    if (inside(corners.rowwise().mean()))
    {
      source += (corners.col(1) - corners.col(0)).cross(corners.col(2) - corners.col(0)).norm();
      target += (images.col(1) - images.col(0)).cross(images.col(2) - images.col(0)).norm();
    }
  }
  return target / source;
}

TEST(SuiteGenerator, CasesAreValidWithGroundTruth)
{
  const std::vector<std::string> names = {"torus", "sheet_bend", "blobby", "eight", "limb_bend",
    "bulges", "limb_thick", "quadruped_sagittal", "quadruped_legs"};
  ASSERT_EQ(smallSuite().size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k)
  {
    const SuiteCase& c = smallSuite()[k];
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.name, names[k]);
    const auto source = densecorr::requireUsableMesh(c.source, c.name + " source");
    const auto target = densecorr::requireUsableMesh(c.target, c.name + " target");
    EXPECT_EQ(source.genus, c.genus);
    EXPECT_EQ(target.genus, c.genus);
    // Genus from the Euler characteristic: 2 - 2g closed, 1 for the sheet.
    const int expected = c.name == "sheet_bend" ? 1 : 2 - 2 * c.genus;
    EXPECT_EQ(eulerCharacteristic(c.source), expected);
    EXPECT_EQ(eulerCharacteristic(c.target), expected);
    // Sizes the tests and the ctest benchmark can afford, both meshes alike.
    EXPECT_GT(c.source.vertexCount(), 500);
    EXPECT_LT(c.target.vertexCount(), 4000);
    ASSERT_EQ(static_cast<int>(c.truth.truth.size()), c.source.vertexCount());
    // The ground truth and the exact maps are points of the other surface.
    for (int v = 0; v < c.source.vertexCount(); ++v)
    {
      const auto& truth = c.truth.truth[v];
      ASSERT_GE(truth.triangle, 0);
      ASSERT_LT(truth.triangle, c.target.triangleCount());
      EXPECT_GE(truth.barycentric.minCoeff(), -1e-12);
      EXPECT_NEAR(truth.barycentric.sum(), 1.0, 1e-12);
      EXPECT_LT(
        (densecorr::position(c.target, truth) - c.sourceToTarget.point.row(v).transpose()).norm(),
        1e-12);
    }
    for (int v = 0; v < c.target.vertexCount(); ++v)
    {
      densecorr::SurfacePoint image;
      image.triangle = c.targetToSource.triangle[v];
      image.barycentric = c.targetToSource.barycentric.row(v).transpose();
      ASSERT_GE(image.triangle, 0);
      EXPECT_GE(image.barycentric.minCoeff(), -1e-12);
      EXPECT_LT(
        (densecorr::position(c.source, image) - c.targetToSource.point.row(v).transpose()).norm(),
        1e-12);
    }
  }
}

TEST(SuiteGenerator, GroundTruthIsTheKnownDeformation)
{
  for (const SuiteCase& c : smallSuite())
  {
    SCOPED_TRACE(c.name);
    if (!c.deformation)
    {
      EXPECT_EQ(c.name, "sheet_bend");
      continue;
    }
    // The deviation of the truth from the shared surface is the remeshings'
    // chord error: small against the size of the mesh (at most 0.0031 here),
    // but for the cow's horn and tail tips, a few edges across, where the
    // two remeshings cut the corners differently (about 0.02).
    const bool cow = c.name.rfind("quadruped", 0) == 0;
    EXPECT_LT(c.truthDeviation, cow ? 0.025 : 0.005);
    // Each source vertex's true image is where the known map takes it, up
    // to the target tessellation's distance from the smooth surface (the
    // torus: 0.0024) or from the source's (the remeshed cases: about the
    // deviation times the map's stretch there: up to 1.2 times it, but 1.8
    // times on limb_thick's forearm, thickened 1.6 times).
    double worst = 0.0;
    for (int v = 0; v < c.source.vertexCount(); ++v)
    {
      const Eigen::Vector3d mapped = c.deformation(c.source.points.row(v).transpose());
      worst = std::max(worst, (densecorr::position(c.target, c.truth.truth[v]) - mapped).norm());
    }
    EXPECT_LT(worst / sqrtArea(c.target), cow ? 0.025 : 0.005);
    EXPECT_LT(worst / sqrtArea(c.target), 1.5 * c.truthDeviation + 0.003);
  }
}

TEST(SuiteGenerator, LandmarksCorrespondAndCutIntoPairedDisks)
{
  for (const SuiteCase& c : smallSuite())
  {
    SCOPED_TRACE(c.name);
    // Landmarks resolve on both meshes (distinct, in range) and correspond:
    // the true image of each source landmark is its target one.
    const auto onSource =
      densecorr::resolveLandmarks(c.landmarks, densecorr::Side::Source, c.source, "source");
    const auto onTarget =
      densecorr::resolveLandmarks(c.landmarks, densecorr::Side::Target, c.target, "target");
    for (std::size_t k = 0; k < onSource.size(); ++k)
    {
      ASSERT_TRUE(onSource[k].isVertex()) << c.landmarks.landmarks[k].name;
      const auto& truth = c.truth.truth[onSource[k].vertex];
      EXPECT_LT(
        (densecorr::position(c.target, truth) - densecorr::position(c.target, onTarget[k])).norm(),
        1e-12)
        << c.landmarks.landmarks[k].name;
    }
    // The paths cut both meshes into the same number of disks.
    const auto sourceCut = densecorr::cutAlongPaths(c.source,
      densecorr::makeCutInput(c.landmarks, densecorr::Side::Source, c.source, "source"), {},
      "source");
    const auto targetCut = densecorr::cutAlongPaths(c.target,
      densecorr::makeCutInput(c.landmarks, densecorr::Side::Target, c.target, "target"), {},
      "target");
    EXPECT_EQ(sourceCut.parts.size(), targetCut.parts.size());
    for (const auto* cut : {&sourceCut, &targetCut})
    {
      for (const auto& part : cut->parts)
      {
        EXPECT_TRUE(part.isDisk());
      }
    }
  }
}

TEST(SuiteGenerator, CutGraphsOfTheHigherGenusCases)
{
  const SuiteCase& torus = suiteCase("torus");
  EXPECT_EQ(torus.landmarks.closedPaths.size(), 4u);
  EXPECT_EQ(torus.landmarks.landmarks.size(), 20u);
  for (const auto& path : torus.landmarks.closedPaths)
  {
    EXPECT_EQ(path.size(), 12u);
  }
  // The paper's genus-two layout: 4 paths of 14 landmarks, each landmark on
  // a path (no interior landmark), cutting 4 patches.
  const SuiteCase& eight = suiteCase("eight");
  EXPECT_EQ(eight.genus, 2);
  EXPECT_EQ(eight.landmarks.closedPaths.size(), 4u);
  EXPECT_EQ(eight.landmarks.landmarks.size(), 22u);
  for (const auto& path : eight.landmarks.closedPaths)
  {
    EXPECT_EQ(path.size(), 14u);
  }
  const auto boundary = eight.landmarks.boundaryLandmarks();
  EXPECT_TRUE(std::all_of(boundary.begin(), boundary.end(), [](bool b) { return b; }));
}

TEST(SuiteGenerator, SemanticLandmarksSitAtTheTips)
{
  // The limb's tips are its extremes along its axis, and its forearm turns
  // through 90 degrees: the hand's tip goes from +x to +y.
  const SuiteCase& limb = suiteCase("limb_bend");
  const auto tip = [&](const char* name, const densecorr::TriangleMesh& mesh, densecorr::Side side)
  {
    const auto points = densecorr::resolveLandmarks(limb.landmarks, side, mesh, "limb");
    return densecorr::position(mesh, points[limb.landmarks.indexOf(name)]);
  };
  const double step = 0.1; // about the small meshes' edge length
  EXPECT_NEAR(tip("hand", limb.source, densecorr::Side::Source).x(),
    limb.source.points.col(0).maxCoeff(), step);
  EXPECT_NEAR(tip("shoulder", limb.source, densecorr::Side::Source).x(),
    limb.source.points.col(0).minCoeff(), step);
  EXPECT_NEAR(tip("hand", limb.target, densecorr::Side::Target).y(),
    limb.target.points.col(1).maxCoeff(), step);
  EXPECT_NEAR(tip("elbow_inside", limb.target, densecorr::Side::Target).norm(), 0.2, step);
  // The elbow's landmarks sit on its narrowest ring (x = 0, radius 0.2), the
  // wrist's where the hand's round end meets the forearm (x = 1.2), and all
  // four of the path's on the limb's top and bottom (y = 0).
  for (const char* name : {"elbow_top", "elbow_bottom", "elbow_inside", "elbow_outside"})
  {
    const Eigen::Vector3d p = tip(name, limb.source, densecorr::Side::Source);
    EXPECT_NEAR(p.x(), 0.0, step) << name;
    EXPECT_NEAR(std::hypot(p.y(), p.z()), 0.2, 0.01) << name;
  }
  for (const char* name : {"wrist_top", "wrist_bottom"})
  {
    EXPECT_NEAR(tip(name, limb.source, densecorr::Side::Source).x(), 1.2, step) << name;
  }
  ASSERT_EQ(limb.landmarks.closedPaths.size(), 1u);
  EXPECT_EQ(limb.landmarks.closedPaths[0].size(), 6u);
  EXPECT_EQ(limb.landmarks.landmarks.size(), 8u);
  for (const int k : limb.landmarks.closedPaths[0])
  {
    const auto& name = limb.landmarks.landmarks[k].name;
    EXPECT_NEAR(tip(name.c_str(), limb.source, densecorr::Side::Source).y(), 0.0, step) << name;
  }
  // The blobby's front tip is its extreme along x.
  const SuiteCase& blobby = suiteCase("blobby");
  const auto front = densecorr::resolveLandmarks(
    blobby.landmarks, densecorr::Side::Source, blobby.source, "blobby")[0];
  EXPECT_EQ(blobby.landmarks.landmarks[0].name, "front");
  EXPECT_NEAR(
    densecorr::position(blobby.source, front).x(), blobby.source.points.col(0).maxCoeff(), 0.02);
  // One path round the rim through the four tips and the four rim points
  // between them; six interior landmarks, three on each side of the rim.
  ASSERT_EQ(blobby.landmarks.closedPaths.size(), 1u);
  EXPECT_EQ(blobby.landmarks.closedPaths[0].size(), 8u);
  EXPECT_EQ(blobby.landmarks.landmarks.size(), 14u);
  const auto onBlobby =
    densecorr::resolveLandmarks(blobby.landmarks, densecorr::Side::Source, blobby.source, "blobby");
  const auto boundary = blobby.landmarks.boundaryLandmarks();
  int above = 0;
  int below = 0;
  for (std::size_t k = 0; k < onBlobby.size(); ++k)
  {
    if (!boundary[k])
    {
      (densecorr::position(blobby.source, onBlobby[k]).z() > 0.0 ? above : below) += 1;
    }
  }
  EXPECT_EQ(above, 3);
  EXPECT_EQ(below, 3);
}

TEST(SuiteGenerator, DeformationsNeitherFoldNorCollapse)
{
  // The known maps keep their orientation round every source vertex, and
  // stretch no direction by more than 3 nor less than 1/3 (the bulges' and
  // limb_thick's range widest, 0.44 to 1.9): locally injective. That they
  // are injective as a whole is by construction (SuiteGenerator.cxx).
  for (const SuiteCase& c : smallSuite())
  {
    if (!c.deformation)
    {
      continue;
    }
    SCOPED_TRACE(c.name);
    const double h = 1e-5;
    double smallest = 1e9;
    double largest = 0.0;
    for (int v = 0; v < c.source.vertexCount(); ++v)
    {
      const Eigen::Vector3d p = c.source.points.row(v).transpose();
      Eigen::Matrix3d jacobian;
      for (int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
        jacobian.col(k) = (c.deformation(p + step) - c.deformation(p - step)) / (2.0 * h);
      }
      ASSERT_GT(jacobian.determinant(), 0.0) << "vertex " << v;
      const Eigen::Vector3d stretches =
        Eigen::JacobiSVD<Eigen::Matrix3d>(jacobian).singularValues();
      smallest = std::min(smallest, stretches.minCoeff());
      largest = std::max(largest, stretches.maxCoeff());
    }
    std::cout << c.name << ": stretches " << smallest << " to " << largest << "\n";
    EXPECT_GT(smallest, 1.0 / 3.0);
    EXPECT_LT(largest, 3.0);
  }
}

TEST(SuiteGenerator, BulgesDoubleTheAreaLocally)
{
  // Within 0.05 of each of the three bulges' peaks (as SuiteGenerator.cxx
  // places them) the target has about twice the source's area (2.1 to 2.2);
  // round the blobby's front and back tips, only what the mild stretch,
  // 1.1 x 0.9, makes of it (1.04 and 0.97).
  const SuiteCase& bulges = suiteCase("bulges");
  const auto near = [](const Eigen::Vector3d& centre, double radius)
  { return [=](const Eigen::Vector3d& p) { return (p - centre).norm() < radius; }; };
  for (const Eigen::Vector3d& peak : {Eigen::Vector3d(0.002, 0.078, 0.188),
         Eigen::Vector3d(0.21, 0.056, -0.091), Eigen::Vector3d(-0.307, 0.007, 0.119)})
  {
    EXPECT_GT(trueAreaRatio(bulges, near(peak, 0.05)), 1.8) << peak.transpose();
  }
  for (const Eigen::Vector3d& tip :
    {Eigen::Vector3d(0.32, 0.117, -0.022), Eigen::Vector3d(-0.491, -0.007, -0.068)})
  {
    EXPECT_NEAR(trueAreaRatio(bulges, near(tip, 0.1)), 1.0, 0.08) << tip.transpose();
  }
  // The blobby's landmarks and path: nothing there marks the bulges.
  const SuiteCase& blobby = suiteCase("blobby");
  ASSERT_EQ(bulges.landmarks.landmarks.size(), blobby.landmarks.landmarks.size());
  for (std::size_t k = 0; k < blobby.landmarks.landmarks.size(); ++k)
  {
    EXPECT_EQ(bulges.landmarks.landmarks[k].name, blobby.landmarks.landmarks[k].name);
  }
  EXPECT_EQ(bulges.landmarks.closedPaths, blobby.landmarks.closedPaths);
}

TEST(SuiteGenerator, LimbThickChangesItsProportions)
{
  // The limb's forearm is 1.6 times as thick over x in [0.45, 0.85] (its
  // radius 0.25 becomes 0.4), its upper arm 1.4 times as long over
  // [-0.85, -0.45]; its elbow and hand stay as they are, its shoulder's tip
  // moves out by the 0.26 the stretch adds.
  const SuiteCase& limb = suiteCase("limb_thick");
  const auto band = [](double from, double to)
  { return [=](const Eigen::Vector3d& p) { return p.x() > from && p.x() < to; }; };
  EXPECT_NEAR(trueAreaRatio(limb, band(0.45, 0.85)), 1.6, 0.05);
  EXPECT_NEAR(trueAreaRatio(limb, band(-0.85, -0.45)), 1.4, 0.05);
  EXPECT_NEAR(trueAreaRatio(limb, band(-0.1, 0.1)), 1.0, 0.02);
  EXPECT_NEAR(trueAreaRatio(limb, band(1.2, 2.0)), 1.0, 0.02);
  EXPECT_NEAR(limb.source.points.col(0).minCoeff(), -1.45, 0.01);
  EXPECT_NEAR(limb.target.points.col(0).minCoeff(), -1.45 - 0.26, 0.01);
  EXPECT_NEAR(limb.target.points.col(0).maxCoeff(), 1.45, 0.01);
  EXPECT_NEAR(limb.target.points.rightCols(2).rowwise().norm().maxCoeff(), 0.4, 0.01);
  // limb_bend's landmarks and path, and the shoulder's ring's top and
  // bottom on the path, where its round end meets the upper arm (x = -1.2).
  ASSERT_EQ(limb.landmarks.closedPaths.size(), 1u);
  EXPECT_EQ(limb.landmarks.closedPaths[0].size(), 8u);
  EXPECT_EQ(limb.landmarks.landmarks.size(), 10u);
  const auto onLimb =
    densecorr::resolveLandmarks(limb.landmarks, densecorr::Side::Source, limb.source, "limb");
  const auto boundary = limb.landmarks.boundaryLandmarks();
  for (const char* name : {"shoulder_top", "shoulder_bottom"})
  {
    const int k = limb.landmarks.indexOf(name);
    EXPECT_TRUE(boundary[k]) << name;
    EXPECT_NEAR(densecorr::position(limb.source, onLimb[k]).x(), -1.2, 0.05) << name;
  }
}

TEST(SuiteGenerator, RemeshingKeepsTheSurface)
{
  const densecorr::TriangleMesh blobby = densecorr::testing::cgalMesh("blobby");
  const auto meshes = densecorr::remeshTwice(blobby, 1000, 1600);
  for (const auto& [mesh, wanted] :
    {std::make_pair(&meshes.source, 1000), std::make_pair(&meshes.target, 1600)})
  {
    SCOPED_TRACE(wanted);
    EXPECT_EQ(densecorr::requireUsableMesh(*mesh, "remeshed").genus, 0);
    EXPECT_GT(mesh->vertexCount(), 0.75 * wanted);
    EXPECT_LT(mesh->vertexCount(), 1.25 * wanted);
    // Every vertex on the input surface: remeshing projects onto it.
    std::vector<Eigen::Vector3d> points;
    for (int v = 0; v < mesh->vertexCount(); ++v)
    {
      points.push_back(mesh->points.row(v).transpose());
    }
    std::vector<double> distances;
    densecorr::closestSurfacePoints(blobby, points, &distances);
    EXPECT_LT(*std::max_element(distances.begin(), distances.end()), 1e-9);
  }
  EXPECT_NEAR(densecorr::surfaceArea(meshes.source), densecorr::surfaceArea(blobby),
    0.01 * densecorr::surfaceArea(blobby));
}
} // namespace
