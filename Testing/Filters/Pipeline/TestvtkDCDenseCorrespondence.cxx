// SPDX-License-Identifier: GPL-3.0-or-later
// The composite filter runs the stage filters, each a conversion and a call
// to Core: its map must be Core's mapPair's, to the last bit.
#include "DenseCorrTestData.h"

#include "densecorr/MapPair.h"
#include "vtkDCDenseCorrespondence.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace
{
namespace dt = densecorr::testing;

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

TEST(vtkDCDenseCorrespondence, MapsAPairExactlyAsCoreDoes)
{
  const std::string landmarks = dt::testingDataPath("bear_bear_bis.landmarks.json");
  auto source = densecorr::vtk::readMesh(dt::cgalMeshPath("bear"));
  auto target = densecorr::vtk::readMesh(dt::cgalMeshPath("bear_bis"));
  vtkNew<vtkDCDenseCorrespondence> job;
  job->SetSourceData(source);
  job->SetTargetData(target);
  job->SetLandmarkFileName(landmarks.c_str());
  job->Update();
  ASSERT_STREQ(job->GetLastError(), "");

  const auto core = densecorr::mapPair(densecorr::vtk::toTriangleMesh(source, "source"),
    densecorr::vtk::toTriangleMesh(target, "target"), densecorr::readLandmarks(landmarks));
  ASSERT_EQ(job->GetOutput(0)->GetNumberOfPoints(), source->GetNumberOfPoints());
  ASSERT_EQ(job->GetOutput(1)->GetNumberOfPoints(), target->GetNumberOfPoints());
  expectSameMap(job->GetOutput(0), "Target", core.source.map);
  expectSameMap(job->GetOutput(1), "Source", core.target.map);
}

} // namespace
