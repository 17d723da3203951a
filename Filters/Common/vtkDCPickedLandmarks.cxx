// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCPickedLandmarks.h"

#include "vtkDCSchema.h"

#include "densecorr/MarkupsLandmarks.h"

#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <sstream>
#include <unordered_map>

vtkStandardNewMacro(vtkDCPickedLandmarks);

namespace
{
constexpr const char* what = "vtkDCPickedLandmarks";

std::vector<vtkIdType> landmarkPoints(const std::vector<vtkIdType>& given, vtkIdType pointCount)
{
  std::vector<vtkIdType> points = given;
  for (vtkIdType i = 0; given.empty() && i < pointCount; ++i)
  {
    points.push_back(i);
  }
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (points[k] < 0 || points[k] >= pointCount)
    {
      throw densecorr::Error(std::string(what) + ": point id " + std::to_string(points[k]) +
        " (landmark " + std::to_string(k + 1) + ") is not a point of the input (" +
        std::to_string(pointCount) + " points)");
    }
  }
  return points;
}

/// The curve a closed or open path property names; `kind` names it.
densecorr::MeshLandmarks::Curve curveOf(const std::string& path, const std::string& kind,
  std::size_t index, const std::unordered_map<std::string, int>& indexOfName)
{
  densecorr::MeshLandmarks::Curve curve;
  curve.where = kind + " " + std::to_string(index) + " (\"" + path + "\")";
  std::string separated = path;
  std::replace(separated.begin(), separated.end(), ',', ' ');
  std::istringstream names(separated);
  for (std::string name; names >> name;)
  {
    const auto found = indexOfName.find(name);
    if (found == indexOfName.end())
    {
      throw densecorr::Error(
        std::string(what) + ": " + curve.where + ": names no landmark \"" + name + "\"");
    }
    curve.points.push_back(found->second);
  }
  return curve;
}
} // namespace

vtkDCPickedLandmarks::vtkDCPickedLandmarks() = default;

vtkDCPickedLandmarks::~vtkDCPickedLandmarks() = default;

void vtkDCPickedLandmarks::AddPointId(vtkIdType id)
{
  this->PointIds.push_back(id);
  this->Modified();
}

void vtkDCPickedLandmarks::ClearPointIds()
{
  if (!this->PointIds.empty())
  {
    this->PointIds.clear();
    this->Modified();
  }
}

vtkIdType vtkDCPickedLandmarks::GetPointId(int i) const
{
  return i >= 0 && i < this->GetNumberOfPointIds() ? this->PointIds[i] : -1;
}

void vtkDCPickedLandmarks::ClearList(std::vector<std::string>& list)
{
  if (!list.empty())
  {
    list.clear();
    this->Modified();
  }
}

const char* vtkDCPickedLandmarks::ItemOf(const std::vector<std::string>& list, int i)
{
  return i >= 0 && i < static_cast<int>(list.size()) ? list[i].c_str() : "";
}

void vtkDCPickedLandmarks::AddLandmarkName(const char* name)
{
  this->LandmarkNames.emplace_back(name ? name : "");
  this->Modified();
}

void vtkDCPickedLandmarks::ClearLandmarkNames()
{
  this->ClearList(this->LandmarkNames);
}

const char* vtkDCPickedLandmarks::GetLandmarkName(int i) const
{
  return ItemOf(this->LandmarkNames, i);
}

void vtkDCPickedLandmarks::AddClosedPath(const char* names)
{
  this->ClosedPaths.emplace_back(names ? names : "");
  this->Modified();
}

void vtkDCPickedLandmarks::ClearClosedPaths()
{
  this->ClearList(this->ClosedPaths);
}

const char* vtkDCPickedLandmarks::GetClosedPath(int i) const
{
  return ItemOf(this->ClosedPaths, i);
}

void vtkDCPickedLandmarks::AddOpenPath(const char* names)
{
  this->OpenPaths.emplace_back(names ? names : "");
  this->Modified();
}

void vtkDCPickedLandmarks::ClearOpenPaths()
{
  this->ClearList(this->OpenPaths);
}

const char* vtkDCPickedLandmarks::GetOpenPath(int i) const
{
  return ItemOf(this->OpenPaths, i);
}

int vtkDCPickedLandmarks::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

void vtkDCPickedLandmarks::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  const std::vector<vtkIdType> points = landmarkPoints(this->PointIds, input->GetNumberOfPoints());
  if (this->LandmarkNames.size() > points.size())
  {
    throw densecorr::Error(std::string(what) + ": " + std::to_string(this->LandmarkNames.size()) +
      " names for " + std::to_string(points.size()) + " points");
  }
  densecorr::MeshLandmarks landmarks;
  landmarks.fileName = what;
  std::unordered_map<std::string, int> indexOfName;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    Eigen::Vector3d position;
    input->GetPoint(points[k], position.data());
    const std::string name =
      k < this->LandmarkNames.size() ? this->LandmarkNames[k] : "L" + std::to_string(k + 1);
    landmarks.points.push_back({name, position,
      "landmark " + std::to_string(k + 1) + " (point " + std::to_string(points[k]) + ")"});
    indexOfName.emplace(name, static_cast<int>(k));
  }
  for (std::size_t c = 0; c < this->ClosedPaths.size(); ++c)
  {
    landmarks.closedCurves.push_back(curveOf(this->ClosedPaths[c], "closed path", c, indexOfName));
  }
  for (std::size_t c = 0; c < this->OpenPaths.size(); ++c)
  {
    landmarks.openCurves.push_back(curveOf(this->OpenPaths[c], "open path", c, indexOfName));
  }
  densecorr::checkMeshLandmarks(landmarks);
  densecorr::vtk::schema::writeLandmarkSet(landmarks, vtkPolyData::GetData(outputVector, 0));
}

void vtkDCPickedLandmarks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointIds:";
  for (const vtkIdType id : this->PointIds)
  {
    os << " " << id;
  }
  os << (this->PointIds.empty() ? " (none: every input point)" : "") << "\n";
  os << indent << "LandmarkNames:";
  for (const std::string& name : this->LandmarkNames)
  {
    os << " \"" << name << "\"";
  }
  os << "\n" << indent << "ClosedPaths:";
  for (const std::string& path : this->ClosedPaths)
  {
    os << " \"" << path << "\"";
  }
  os << "\n" << indent << "OpenPaths:";
  for (const std::string& path : this->OpenPaths)
  {
    os << " \"" << path << "\"";
  }
  os << "\n";
}
