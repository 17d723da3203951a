// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCMeshReader.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/MeshValidation.h"
#include "densecorr/OFFReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>

vtkStandardNewMacro(vtkDCMeshReader);

namespace
{
std::string lowerExtension(const std::string& fileName)
{
  std::string extension = vtksys::SystemTools::GetFilenameLastExtension(fileName);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Collects the error messages a VTK reader emits, so they can be reported
/// as one densecorr::Error instead of scattered output.
class ErrorCollector
{
public:
  explicit ErrorCollector(vtkAlgorithm* reader)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void* callData)
      {
        auto* self = static_cast<ErrorCollector*>(clientData);
        if (callData && self->Messages.empty())
        {
          self->Messages = static_cast<const char*>(callData);
        }
      });
    reader->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    reader->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  std::string Messages;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

vtkSmartPointer<vtkAlgorithm> vtkReaderFor(const std::string& extension, const char* fileName)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(fileName);
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(fileName);
    reader = legacy;
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(fileName);
    reader = ply;
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(fileName);
    reader = obj;
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(fileName);
    reader = stl;
  }
  return reader;
}

bool fileContains(const std::string& fileName, const std::string& text)
{
  std::ifstream in(fileName, std::ios::binary);
  std::string chunk(1 << 16, '\0');
  in.read(&chunk[0], static_cast<std::streamsize>(chunk.size()));
  chunk.resize(static_cast<std::size_t>(in.gcount()));
  return chunk.find(text) != std::string::npos;
}

vtkSmartPointer<vtkPolyData> readWithVTK(const std::string& fileName, const std::string& extension)
{
  auto reader = vtkReaderFor(extension, fileName.c_str());
  ErrorCollector errors(reader);
  reader->Update();
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const bool appendedXML = extension == ".vtp" && (!output || output->GetNumberOfPoints() == 0) &&
    fileContains(fileName, "format=\"appended\"");
  if (!errors.Messages.empty() || !output || appendedXML)
  {
    std::string message = fileName + ": could not be read";
    if (!errors.Messages.empty())
    {
      message += " (" + errors.Messages + ")";
    }
    if (appendedXML || errors.Messages.find("not well-formed") != std::string::npos)
    {
      message += ". XML files written in appended mode (VTK's default) cannot be read by this "
                 "VTK; write it again in binary (inline) or ascii data mode, e.g. in ParaView "
                 "'Save Data' with Data Mode 'Binary', or from Python with "
                 "writer.SetDataModeToBinary()";
    }
    throw densecorr::Error(message);
  }
  return output;
}
} // namespace

vtkDCMeshReader::vtkDCMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkDCMeshReader::~vtkDCMeshReader()
{
  this->SetFileName(nullptr);
}

bool vtkDCMeshReader::CanReadFile(const char* fileName)
{
  const std::string extension = lowerExtension(fileName ? fileName : "");
  return extension == ".off" || vtkReaderFor(extension, fileName) != nullptr;
}

void vtkDCMeshReader::ExecuteData(vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ValidationSummary.clear();
  if (!this->FileName || !*this->FileName)
  {
    throw densecorr::Error("vtkDCMeshReader: no FileName given");
  }
  const std::string fileName = this->FileName;
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    throw densecorr::Error(fileName + ": no such file");
  }
  const std::string extension = lowerExtension(fileName);
  vtkSmartPointer<vtkPolyData> mesh;
  if (extension == ".off")
  {
    mesh = densecorr::vtk::toPolyData(densecorr::readOFF(fileName));
  }
  else if (CanReadFile(fileName.c_str()))
  {
    mesh = densecorr::vtk::triangulateInOrder(readWithVTK(fileName, extension));
  }
  else
  {
    throw densecorr::Error(fileName + ": unknown mesh format '" + extension +
      "' (densecorr reads .vtp, .vtk, .ply, .obj, .stl and .off)");
  }
  if (this->Validate)
  {
    const auto triangles = densecorr::vtk::toTriangleMesh(mesh, fileName);
    const auto report = densecorr::requireUsableMesh(triangles, fileName);
    this->ValidationSummary = report.summary();
    if (report.unreferencedPoints > 0 || report.components > 1)
    {
      vtkWarningMacro(<< fileName << ": " << this->ValidationSummary);
    }
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(mesh);
}

void vtkDCMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Validate: " << (this->Validate ? "on" : "off") << "\n";
}
