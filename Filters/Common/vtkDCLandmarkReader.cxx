// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCLandmarkReader.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/MarkupsLandmarks.h"

#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>

vtkStandardNewMacro(vtkDCLandmarkReader);

namespace
{
/// The mesh on the optional input, or none.
std::optional<densecorr::TriangleMesh> inputMesh(vtkInformationVector* input)
{
  if (input->GetNumberOfInformationObjects() == 0)
  {
    return std::nullopt;
  }
  return densecorr::vtk::toTriangleMesh(
    densecorr::vtk::triangulateInOrder(vtkPolyData::GetData(input, 0)), "the landmarks' mesh");
}

densecorr::MeshLandmarks readSide(const std::string& fileName, densecorr::Side side,
  const std::optional<densecorr::TriangleMesh>& mesh)
{
  const densecorr::TriangleMesh* placeOn = mesh ? &*mesh : nullptr;
  const std::string meshName = "the mesh on the reader's input";
  if (densecorr::meshLandmarkFormatOf(fileName))
  {
    const densecorr::MeshLandmarks landmarks = densecorr::readMeshLandmarks(fileName);
    if (!placeOn)
    {
      return landmarks;
    }
    densecorr::MeshLandmarks placed = densecorr::meshLandmarksOf(
      densecorr::landmarkFileOf(landmarks), densecorr::Side::Source, placeOn, meshName);
    placed.fileName = landmarks.fileName;
    return placed;
  }
  return densecorr::meshLandmarksOf(densecorr::readLandmarks(fileName), side, placeOn, meshName);
}
} // namespace

vtkDCLandmarkReader::vtkDCLandmarkReader() = default;

vtkDCLandmarkReader::~vtkDCLandmarkReader()
{
  this->SetFileName(nullptr);
}

bool vtkDCLandmarkReader::CanReadFile(const char* fileName)
{
  std::string name = fileName ? fileName : "";
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::string json = ".json";
  return densecorr::meshLandmarkFormatOf(name) ||
    (name.size() > json.size() && name.compare(name.size() - json.size(), json.size(), json) == 0);
}

int vtkDCLandmarkReader::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkDCLandmarkReader::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    throw densecorr::Error("vtkDCLandmarkReader: no FileName given");
  }
  const auto side = this->Side == SOURCE ? densecorr::Side::Source : densecorr::Side::Target;
  densecorr::vtk::schema::writeLandmarkSet(
    readSide(this->FileName, side, inputMesh(inputVector[0])),
    vtkPolyData::GetData(outputVector, 0));
}

void vtkDCLandmarkReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Side: " << (this->Side == SOURCE ? "source" : "target") << "\n";
}
