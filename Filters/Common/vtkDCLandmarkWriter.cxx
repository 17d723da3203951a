// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCLandmarkWriter.h"

#include "vtkDCSchema.h"

#include "densecorr/FileWriting.h"
#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"

#include <vtkDataSet.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkDCLandmarkWriter);

vtkDCLandmarkWriter::vtkDCLandmarkWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkDCLandmarkWriter::~vtkDCLandmarkWriter()
{
  this->SetFileName(nullptr);
}

int vtkDCLandmarkWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// The text of FileName: one mesh's landmarks in the format its name
/// gives, or, with a second mesh's, the pair as a densecorr landmark file.
std::string landmarkText(vtkDataSet* first, vtkDataSet* second, const std::string& fileName)
{
  using densecorr::vtk::schema::readLandmarkSet;
  const densecorr::MeshLandmarks landmarks = readLandmarkSet(first, "the landmarks on input 0");
  const auto perMesh = densecorr::meshLandmarkFormatOf(fileName);
  if (!second)
  {
    if (!perMesh)
    {
      throw densecorr::Error(fileName + ": one mesh's landmarks are written as " +
        densecorr::meshLandmarkEndings + "; a densecorr landmark file needs both meshes' " +
        "(connect the other mesh's landmarks on input 1)");
    }
    return densecorr::formatMeshLandmarks(landmarks, *perMesh, fileName);
  }
  if (perMesh)
  {
    throw densecorr::Error(fileName + ": a pair of meshes' landmarks is written as a densecorr " +
      "landmark file (.landmarks.json), not as a file of one mesh's landmarks");
  }
  return densecorr::formatLandmarks(
    densecorr::pairMeshLandmarks(landmarks, readLandmarkSet(second, "the landmarks on input 1")),
    fileName);
}
} // namespace

void vtkDCLandmarkWriter::WriteData()
{
  this->LastError.clear();
  try
  {
    if (!this->FileName || !*this->FileName)
    {
      throw densecorr::Error("vtkDCLandmarkWriter: no FileName given");
    }
    densecorr::replaceWholeFile(this->FileName,
      landmarkText(vtkDataSet::SafeDownCast(this->GetInputDataObject(0, 0)),
        vtkDataSet::SafeDownCast(this->GetInputDataObject(1, 0)), this->FileName));
  }
  catch (const densecorr::Error& error)
  {
    this->LastError = error.what();
    this->SetErrorCode(vtkErrorCode::UserError);
    vtkErrorMacro(<< error.what());
  }
}

void vtkDCLandmarkWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
