// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCPathCutter.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"
#include "densecorr/SegmentMesh.h"

#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <vector>

vtkStandardNewMacro(vtkDCPathCutter);

namespace
{
/// Carries the input's point data to every output point by its input
/// location, and the input's cell data to every output triangle. Points that
/// no triangle uses, points that lie on hole patches away from the input's
/// points, and the patches' cells get the arrays' null values.
void carryInputData(vtkPolyData* input, const densecorr::SegmentedMesh& cut, vtkPolyData* output)
{
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  const vtkIdType points = cut.pointCount();
  out->InterpolateAllocate(in, points);
  vtkNew<vtkIdList> corners;
  std::vector<double> weights;
  for (vtkIdType v = 0; v < points; ++v)
  {
    corners->Reset();
    weights.clear();
    bool onInput = cut.inputTriangleOfPoint[v] >= 0;
    for (int k = 0; k < 3 && onInput; ++k)
    {
      const int corner = cut.inputTriangles(cut.inputTriangleOfPoint[v], k);
      const double weight = cut.inputBarycentric(v, k);
      if (weight > 0.0)
      {
        onInput = onInput && corner < cut.ownPoints;
        corners->InsertNextId(corner);
        weights.push_back(weight);
      }
    }
    if (onInput && !weights.empty())
    {
      out->InterpolatePoint(in, v, corners, weights.data());
    }
    else
    {
      out->NullData(v);
    }
  }
  vtkCellData* cellsIn = input->GetCellData();
  vtkCellData* cellsOut = output->GetCellData();
  cellsOut->CopyAllocate(cellsIn, cut.triangleCount());
  for (vtkIdType f = 0; f < cut.triangleCount(); ++f)
  {
    const int from = cut.inputTriangleOfTriangle[f];
    if (from < cut.patchStart)
    {
      cellsOut->CopyData(cellsIn, from, f);
    }
    else
    {
      cellsOut->NullData(f);
    }
  }
}
} // namespace

vtkDCPathCutter::vtkDCPathCutter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

int vtkDCPathCutter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    return this->Superclass::FillInputPortInformation(port, info);
  }
  return FillLandmarkPortInformation(info);
}

densecorr::LandmarkFile vtkDCPathCutter::ReadLandmarks(vtkInformationVector** inputVector) const
{
  if (const auto onPort = densecorr::vtk::schema::readLandmarkPort(
        inputVector, 1, "vtkDCPathCutter: the landmarks (input 1)"))
  {
    return densecorr::landmarkFileOf(*onPort);
  }
  if (this->Landmarks)
  {
    return *this->Landmarks;
  }
  if (!this->LandmarkFileName || !*this->LandmarkFileName)
  {
    throw densecorr::Error(
      "vtkDCPathCutter: no landmarks: give LandmarkFileName or connect them on input 1");
  }
  return densecorr::readLandmarks(this->LandmarkFileName);
}

vtkDCPathCutter::~vtkDCPathCutter()
{
  this->SetLandmarkFileName(nullptr);
}

vtkPolyData* vtkDCPathCutter::GetPaths()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

void vtkDCPathCutter::SetLandmarks(std::shared_ptr<const densecorr::LandmarkFile> landmarks)
{
  if (this->Landmarks != landmarks)
  {
    this->Landmarks = std::move(landmarks);
    this->Modified();
  }
}

void vtkDCPathCutter::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* rawInput = vtkPolyData::GetData(inputVector[0], 0);
  const auto file = this->ReadLandmarks(inputVector);
  const auto side = this->Side == SOURCE ? densecorr::Side::Source : densecorr::Side::Target;
  const std::string meshName = std::string(densecorr::sideName(side)) + " mesh";
  auto input = densecorr::vtk::triangulateInOrder(rawInput);
  const auto mesh = densecorr::vtk::toTriangleMesh(input, meshName);
  const auto landmarks = densecorr::makeCutInput(file, side, mesh, meshName);

  densecorr::SegmentOptions options;
  options.cut.method = this->GeodesicMethod == SMOOTH ? densecorr::GeodesicMethod::Smooth
                                                      : densecorr::GeodesicMethod::EdgeDijkstra;
  options.cut.allowNonDiskParts = this->AllowNonDiskParts;
  options.cut.snap = this->Snap;
  options.cut.progress = this->ProgressRange(0.0, 0.95);
  options.fillHoles = this->FillHoles;
  const auto segmentation = densecorr::segmentMesh(mesh, landmarks, options, meshName);
  for (const auto& warning : segmentation.warnings)
  {
    this->Warn(warning);
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(
    densecorr::vtk::toPolyData({segmentation.mesh.position, segmentation.mesh.triangles}));
  carryInputData(input, segmentation.mesh, output);
  densecorr::vtk::schema::writeSegmentation(
    segmentation, output, vtkPolyData::GetData(outputVector, 1));
}

void vtkDCPathCutter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "LandmarkFileName: " << (this->LandmarkFileName ? this->LandmarkFileName : "(none)")
     << "\n";
  os << indent << "Side: " << (this->Side == SOURCE ? "source" : "target") << "\n";
  os << indent
     << "GeodesicMethod: " << (this->GeodesicMethod == SMOOTH ? "smooth" : "edge Dijkstra") << "\n";
  os << indent << "AllowNonDiskParts: " << (this->AllowNonDiskParts ? "on" : "off") << "\n";
  os << indent << "FillHoles: " << (this->FillHoles ? "on" : "off") << "\n";
  os << indent << "Snap: " << this->Snap << "\n";
}
