// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDCDenseCorrespondence's parameters (issue 12): each stage parameter is
// the composite's too, with the stage's default and range, and reaches the
// stage that uses it; and the composite, whose stages are each a conversion
// and a call to Core, maps a pair exactly as Core's mapPair does.
#include "DenseCorrTestData.h"
#include "densecorr/Landmarks.h"
#include "densecorr/MapPair.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCCorrespondenceExtractor.h"
#include "vtkDCDenseCorrespondence.h"
#include "vtkDCMapRefiner.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <vector>

namespace
{
using Job = vtkDCDenseCorrespondence;
namespace dt = densecorr::testing;

vtkDCPathCutter* cutter(Job* job, int stage)
{
  return vtkDCPathCutter::SafeDownCast(job->GetStage(stage));
}
vtkDCABFFlattener* flattener(Job* job, int stage)
{
  return vtkDCABFFlattener::SafeDownCast(job->GetStage(stage));
}

void sphereAndEllipsoid(Job* job)
{
  job->SetSourceData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere")));
  job->SetTargetData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("ellipsoid")));
  job->SetLandmarkFileName(
    densecorr::testing::testingDataPath("sphere_ellipsoid.landmarks.json").c_str());
}
void expectSameMap(vtkPolyData* output, const std::string& other, const densecorr::PointMap& map)
{
  vtkDataArray* cells = output->GetPointData()->GetArray((other + "CellId").c_str());
  vtkDataArray* weights = output->GetPointData()->GetArray((other + "Barycentric").c_str());
  vtkDataArray* points = output->GetPointData()->GetArray((other + "Point").c_str());
  ASSERT_TRUE(cells && weights && points);
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    ASSERT_EQ(cells->GetComponent(v, 0), map.inputTriangle[v]) << "point " << v;
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(weights->GetComponent(v, k), map.inputBarycentric(v, k)) << "point " << v;
      ASSERT_EQ(points->GetComponent(v, k), map.point(v, k)) << "point " << v;
    }
  }
}

/// The composite against Core's mapPair on a pair of CGAL's meshes (the
/// bear pair unless said otherwise), with and without the refinement: the
/// same map to the last bit, and the same automatic slits.
void expectTheMapOfCore(bool refine, const std::string& sourceMesh = "bear",
  const std::string& targetMesh = "bear_bis",
  const std::string& landmarkFile = "bear_bear_bis.landmarks.json")
{
  const std::string landmarks = dt::testingDataPath(landmarkFile);
  auto source = densecorr::vtk::readMesh(dt::cgalMeshPath(sourceMesh));
  auto target = densecorr::vtk::readMesh(dt::cgalMeshPath(targetMesh));
  vtkNew<vtkDCDenseCorrespondence> job;
  job->SetSourceData(source);
  job->SetTargetData(target);
  job->SetLandmarkFileName(landmarks.c_str());
  job->SetRefine(refine);
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");

  densecorr::MapOptions options;
  options.refine = refine;
  const auto core = densecorr::mapPair(densecorr::vtk::toTriangleMesh(source, "source"),
    densecorr::vtk::toTriangleMesh(target, "target"), densecorr::readLandmarks(landmarks), options);
  ASSERT_EQ(job->GetOutput(0)->GetNumberOfPoints(), source->GetNumberOfPoints());
  ASSERT_EQ(job->GetOutput(1)->GetNumberOfPoints(), target->GetNumberOfPoints());
  expectSameMap(job->GetOutput(0), "Target", core.source.map);
  expectSameMap(job->GetOutput(1), "Source", core.target.map);
  EXPECT_EQ(job->GetStageSeconds(Job::MAP_REFINEMENT) > 0.0, refine);
  const auto slits = job->GetAutomaticOpenPaths();
  ASSERT_EQ(slits.size(), core.automaticSlits.size());
  const auto file = densecorr::readLandmarks(landmarks);
  for (std::size_t s = 0; s < slits.size(); ++s)
  {
    ASSERT_EQ(slits[s].size(), core.automaticSlits[s].path.size());
    for (std::size_t k = 0; k < slits[s].size(); ++k)
    {
      EXPECT_EQ(slits[s][k], file.landmarks[core.automaticSlits[s].path[k]].name);
    }
  }
}

TEST(vtkDCDenseCorrespondence, MapsAPairExactlyAsCoreDoes)
{
  expectTheMapOfCore(false);
}

TEST(vtkDCDenseCorrespondence, RefinesAPairExactlyAsCoreDoes)
{
  expectTheMapOfCore(true);
}

TEST(vtkDCDenseCorrespondence, ProgressOnlyRisesWhileTheSlitsAreDecided)
{
  // The source is cut and flattened to decide the slits, then cut again
  // with them: all of it within cut source's share, so that a progress bar
  // never goes back.
  vtkNew<vtkDCDenseCorrespondence> job;
  job->SetSourceData(densecorr::vtk::readMesh(dt::cgalMeshPath("cow")));
  job->SetTargetData(densecorr::vtk::readMesh(dt::cgalMeshPath("bull")));
  job->SetLandmarkFileName(dt::testingDataPath("cow_bull_horns.landmarks.json").c_str());
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> watch;
  watch->SetClientData(&progress);
  watch->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<std::vector<double>*>(data)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  job->AddObserver(vtkCommand::ProgressEvent, watch);
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");
  ASSERT_FALSE(job->GetAutomaticOpenPaths().empty());
  ASSERT_GT(progress.size(), 10u);
  for (std::size_t k = 1; k < progress.size(); ++k)
  {
    EXPECT_GE(progress[k], progress[k - 1]) << "report " << k;
  }
  EXPECT_EQ(progress.back(), 1.0);
}

TEST(vtkDCDenseCorrespondence, SlitsAPairExactlyAsCoreDoes)
{
  // The cow's tail, horns and ears get slits, decided on the cow's
  // flattening: the composite plans them as Core does and maps alike.
  expectTheMapOfCore(false, "cow", "bull", "cow_bull_horns.landmarks.json");
}

} // namespace

TEST(vtkDCDenseCorrespondence, DefaultsAreTheStagesDefaults)
{
  vtkNew<Job> job;
  vtkNew<vtkDCPathCutter> cut;
  vtkNew<vtkDCABFFlattener> flatten;
  vtkNew<vtkDCBoundaryTransfer> transfer;
  vtkNew<vtkDCCageDeformer> cage;
  vtkNew<vtkDCMapRefiner> refine;
  EXPECT_EQ(job->GetGeodesicMethod(), cut->GetGeodesicMethod());
  EXPECT_EQ(job->GetAllowNonDiskParts(), cut->GetAllowNonDiskParts());
  EXPECT_EQ(job->GetFillHoles(), cut->GetFillHoles());
  EXPECT_EQ(job->GetSnap(), cut->GetSnap());
  EXPECT_EQ(job->GetMaximumIterations(), flatten->GetMaximumIterations());
  EXPECT_EQ(job->GetMinimumAngle(), flatten->GetMinimumAngle());
  EXPECT_EQ(job->GetMaximumAngle(), flatten->GetMaximumAngle());
  EXPECT_EQ(job->GetReference(), transfer->GetReference());
  EXPECT_EQ(job->GetMaximumSteps(), cage->GetMaximumSteps());
  EXPECT_EQ(job->GetRefinementMaximumIterations(), refine->GetMaximumIterations());
  EXPECT_EQ(job->GetRefinementRelativeDecrease(), refine->GetRelativeDecrease());
  EXPECT_FALSE(job->GetRefine());
  // The one default that differs, on purpose: the check is off.
  EXPECT_EQ(job->GetOutsideTolerance(), VTK_DOUBLE_MAX);
}

TEST(vtkDCDenseCorrespondence, RangesAreTheStagesRanges)
{
  vtkNew<Job> job;
  vtkNew<vtkDCPathCutter> cut;
  vtkNew<vtkDCABFFlattener> flatten;
  vtkNew<vtkDCBoundaryTransfer> transfer;
  vtkNew<vtkDCCageDeformer> cage;
  vtkNew<vtkDCCorrespondenceExtractor> extract;
  vtkNew<vtkDCMapRefiner> refine;
  EXPECT_EQ(job->GetRefinementMaximumIterationsMinValue(), refine->GetMaximumIterationsMinValue());
  EXPECT_EQ(job->GetRefinementMaximumIterationsMaxValue(), refine->GetMaximumIterationsMaxValue());
  EXPECT_EQ(job->GetRefinementRelativeDecreaseMinValue(), refine->GetRelativeDecreaseMinValue());
  EXPECT_EQ(job->GetRefinementRelativeDecreaseMaxValue(), refine->GetRelativeDecreaseMaxValue());
  EXPECT_EQ(job->GetGeodesicMethodMinValue(), cut->GetGeodesicMethodMinValue());
  EXPECT_EQ(job->GetGeodesicMethodMaxValue(), cut->GetGeodesicMethodMaxValue());
  EXPECT_EQ(job->GetSnapMinValue(), cut->GetSnapMinValue());
  EXPECT_EQ(job->GetSnapMaxValue(), cut->GetSnapMaxValue());
  EXPECT_EQ(job->GetMaximumIterationsMinValue(), flatten->GetMaximumIterationsMinValue());
  EXPECT_EQ(job->GetMaximumIterationsMaxValue(), flatten->GetMaximumIterationsMaxValue());
  EXPECT_EQ(job->GetMinimumAngleMinValue(), flatten->GetMinimumAngleMinValue());
  EXPECT_EQ(job->GetMinimumAngleMaxValue(), flatten->GetMinimumAngleMaxValue());
  EXPECT_EQ(job->GetMaximumAngleMinValue(), flatten->GetMaximumAngleMinValue());
  EXPECT_EQ(job->GetMaximumAngleMaxValue(), flatten->GetMaximumAngleMaxValue());
  EXPECT_EQ(job->GetReferenceMinValue(), transfer->GetReferenceMinValue());
  EXPECT_EQ(job->GetReferenceMaxValue(), transfer->GetReferenceMaxValue());
  EXPECT_EQ(job->GetMaximumStepsMinValue(), cage->GetMaximumStepsMinValue());
  EXPECT_EQ(job->GetMaximumStepsMaxValue(), cage->GetMaximumStepsMaxValue());
  EXPECT_EQ(job->GetOutsideToleranceMinValue(), extract->GetOutsideToleranceMinValue());
  EXPECT_EQ(job->GetOutsideToleranceMaxValue(), extract->GetOutsideToleranceMaxValue());
  // The convenience setters set the stages' enum values.
  job->SetGeodesicMethodToEdgeDijkstra();
  EXPECT_EQ(job->GetGeodesicMethod(), vtkDCPathCutter::EDGE_DIJKSTRA);
  job->SetGeodesicMethodToSmooth();
  EXPECT_EQ(job->GetGeodesicMethod(), vtkDCPathCutter::SMOOTH);
  job->SetReferenceToSource();
  EXPECT_EQ(job->GetReference(), vtkDCBoundaryTransfer::SOURCE);
  job->SetReferenceToTarget();
  EXPECT_EQ(job->GetReference(), vtkDCBoundaryTransfer::TARGET);
  job->SetReferenceToLowerDistortion();
  EXPECT_EQ(job->GetReference(), vtkDCBoundaryTransfer::LOWER_DISTORTION);
  EXPECT_EQ(job->GetStage(-1), nullptr);
  EXPECT_EQ(job->GetStage(Job::NUMBER_OF_STAGES), nullptr);
}

TEST(vtkDCDenseCorrespondence, EveryParameterReachesItsStages)
{
  vtkNew<Job> job;
  sphereAndEllipsoid(job);
  job->SetGeodesicMethodToEdgeDijkstra();
  job->AllowNonDiskPartsOn();
  job->FillHolesOff();
  job->SetSnap(0.05);
  job->SetMaximumIterations(0);
  job->SetMinimumAngle(5.0);
  job->SetMaximumAngle(170.0);
  job->SetReferenceToSource();
  job->SetMaximumSteps(777);
  job->RefineOn();
  job->SetRefinementMaximumIterations(7);
  job->SetRefinementRelativeDecrease(0.25);
  job->SetOutsideTolerance(0.5);
  job->Update();
  EXPECT_STREQ(job->GetLastError(), "");
  for (int s : {Job::CUT_SOURCE, Job::CUT_TARGET})
  {
    ASSERT_NE(cutter(job, s), nullptr);
    EXPECT_EQ(cutter(job, s)->GetGeodesicMethod(), vtkDCPathCutter::EDGE_DIJKSTRA);
    EXPECT_TRUE(cutter(job, s)->GetAllowNonDiskParts());
    EXPECT_FALSE(cutter(job, s)->GetFillHoles());
    EXPECT_EQ(cutter(job, s)->GetSnap(), 0.05);
  }
  EXPECT_EQ(cutter(job, Job::CUT_SOURCE)->GetSide(), vtkDCPathCutter::SOURCE);
  EXPECT_EQ(cutter(job, Job::CUT_TARGET)->GetSide(), vtkDCPathCutter::TARGET);
  for (int s : {Job::FLATTEN_SOURCE, Job::FLATTEN_TARGET})
  {
    ASSERT_NE(flattener(job, s), nullptr);
    EXPECT_EQ(flattener(job, s)->GetMaximumIterations(), 0);
    EXPECT_EQ(flattener(job, s)->GetMinimumAngle(), 5.0);
    EXPECT_EQ(flattener(job, s)->GetMaximumAngle(), 170.0);
  }
  auto* transfer = vtkDCBoundaryTransfer::SafeDownCast(job->GetStage(Job::BOUNDARY_TRANSFER));
  ASSERT_NE(transfer, nullptr);
  EXPECT_EQ(transfer->GetReference(), vtkDCBoundaryTransfer::SOURCE);
  auto* cage = vtkDCCageDeformer::SafeDownCast(job->GetStage(Job::CAGE_DEFORMATION));
  ASSERT_NE(cage, nullptr);
  EXPECT_EQ(cage->GetMaximumSteps(), 777);
  auto* refine = vtkDCMapRefiner::SafeDownCast(job->GetStage(Job::MAP_REFINEMENT));
  ASSERT_NE(refine, nullptr);
  EXPECT_EQ(refine->GetMaximumIterations(), 7);
  EXPECT_EQ(refine->GetRelativeDecrease(), 0.25);
  auto* extract = vtkDCCorrespondenceExtractor::SafeDownCast(job->GetStage(Job::EXTRACTION));
  ASSERT_NE(extract, nullptr);
  EXPECT_EQ(extract->GetOutsideTolerance(), 0.5);

  // And they act there: no ABF++ iteration on either side (so no part
  // converged), the source gave every boundary.
  for (vtkPolyData* flat : {job->GetFlatSource(), job->GetFlatTarget()})
  {
    vtkFieldData* field = flat->GetFieldData();
    ASSERT_NE(field->GetArray("PartIterations"), nullptr);
    EXPECT_EQ(field->GetArray("PartIterations")->GetRange()[1], 0.0);
    EXPECT_EQ(field->GetArray("PartConverged")->GetRange()[1], 0.0);
  }
  vtkDataArray* gave = job->GetAlignedSource()->GetFieldData()->GetArray("PartGaveBoundary");
  ASSERT_NE(gave, nullptr);
  EXPECT_EQ(gave->GetRange()[0], 1.0);
  // The extractor read the refiner's output.
  vtkDataArray* refined = job->GetAlignedSource()->GetFieldData()->GetArray("PartRefined");
  ASSERT_NE(refined, nullptr);
  EXPECT_EQ(refined->GetRange()[0], 1.0);
  EXPECT_GT(job->GetStageSeconds(Job::MAP_REFINEMENT), 0.0);

  std::ostringstream print;
  job->Print(print);
  for (const char* line :
    {"GeodesicMethod: edge Dijkstra", "AllowNonDiskParts: on", "FillHoles: off", "Snap: 0.05",
      "MaximumIterations: 0", "MinimumAngle: 5", "MaximumAngle: 170", "Reference: source",
      "MaximumSteps: 777", "Refine: on", "RefinementMaximumIterations: 7",
      "RefinementRelativeDecrease: 0.25", "OutsideTolerance: 0.5"})
  {
    EXPECT_NE(print.str().find(line), std::string::npos) << line << " in\n" << print.str();
  }
}

TEST(vtkDCDenseCorrespondence, DefaultsMapTheSpheresAndPrint)
{
  vtkNew<Job> job;
  sphereAndEllipsoid(job);
  job->Update();
  EXPECT_STREQ(job->GetLastError(), "");
  auto* extract = vtkDCCorrespondenceExtractor::SafeDownCast(job->GetStage(Job::EXTRACTION));
  EXPECT_EQ(extract->GetOutsideTolerance(), VTK_DOUBLE_MAX);
  EXPECT_EQ(flattener(job, Job::FLATTEN_SOURCE)->GetMaximumIterations(), 20);
  // With the default iterations ABF++ converges on the spheres.
  EXPECT_EQ(job->GetFlatSource()->GetFieldData()->GetArray("PartConverged")->GetRange()[0], 1.0);
  std::ostringstream print;
  job->Print(print);
  EXPECT_NE(print.str().find("OutsideTolerance: off"), std::string::npos) << print.str();
  EXPECT_NE(print.str().find("Reference: lower distortion"), std::string::npos) << print.str();
}

TEST(vtkDCDenseCorrespondence, RunsOnlyTheStagesWhoseInputsChanged)
{
  const auto read = []
  {
    return std::make_shared<densecorr::LandmarkFile>(
      densecorr::readLandmarks(dt::testingDataPath("sphere_ellipsoid.landmarks.json")));
  };
  vtkNew<Job> job;
  sphereAndEllipsoid(job);
  job->SetLandmarks(read());
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");
  const auto timeOf = [&](int stage)
  { return job->GetStage(stage)->GetOutputDataObject(0)->GetMTime(); };
  const vtkMTimeType cutSource = timeOf(Job::CUT_SOURCE);
  const vtkMTimeType flatSource = timeOf(Job::FLATTEN_SOURCE);
  const vtkMTimeType cutTarget = timeOf(Job::CUT_TARGET);
  // A later stage's parameter: no cut or flattening runs again.
  job->SetMaximumSteps(job->GetMaximumSteps() + 1);
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");
  EXPECT_EQ(timeOf(Job::CUT_SOURCE), cutSource);
  EXPECT_EQ(timeOf(Job::FLATTEN_SOURCE), flatSource);
  EXPECT_EQ(timeOf(Job::CUT_TARGET), cutTarget);
  // A new target with landmarks whose source side is the same (a batch's
  // next target): the template's cut and flattening are kept, the target's
  // run, and the map is the one a fresh job makes.
  job->SetLandmarks(read());
  vtkNew<vtkPolyData> target;
  target->DeepCopy(job->GetInputDataObject(1, 0));
  job->SetTargetData(target);
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");
  EXPECT_EQ(timeOf(Job::CUT_SOURCE), cutSource);
  EXPECT_EQ(timeOf(Job::FLATTEN_SOURCE), flatSource);
  EXPECT_GT(timeOf(Job::CUT_TARGET), cutTarget);
  vtkNew<Job> fresh;
  sphereAndEllipsoid(fresh);
  fresh->Update();
  vtkDataArray* reused = job->GetSourceOutput()->GetPointData()->GetArray("TargetPoint");
  vtkDataArray* made = fresh->GetSourceOutput()->GetPointData()->GetArray("TargetPoint");
  ASSERT_EQ(reused->GetNumberOfTuples(), made->GetNumberOfTuples());
  for (vtkIdType i = 0; i < made->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(reused->GetComponent(i, k), made->GetComponent(i, k));
    }
  }
}
