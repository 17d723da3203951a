// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCAttributeTransfer.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/MapTransfer.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDCAttributeTransfer);

namespace
{
namespace schema = densecorr::vtk::schema;

bool isMapArray(const std::string& name)
{
  for (const char* side : {"Target", "Source"})
  {
    for (const char* suffix :
      {schema::CellIdSuffix, schema::BarycentricSuffix, schema::PointSuffix})
    {
      if (name == std::string(side) + suffix)
      {
        return true;
      }
    }
  }
  return false;
}

/// Labels: every numeric type but the floating-point ones.
bool holdsIntegers(vtkDataArray* array)
{
  return array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE;
}

Eigen::MatrixXd valuesOf(vtkDataArray* array)
{
  Eigen::MatrixXd values(array->GetNumberOfTuples(), array->GetNumberOfComponents());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < array->GetNumberOfComponents(); ++k)
    {
      values(i, k) = array->GetComponent(i, k);
    }
  }
  return values;
}

/// A new array like `like` (name, type, components) holding `values`; NaN
/// rows become -1 in an integer array.
vtkSmartPointer<vtkDataArray> arrayLike(vtkDataArray* like, const Eigen::MatrixXd& values)
{
  vtkSmartPointer<vtkDataArray> array = vtkSmartPointer<vtkDataArray>::Take(like->NewInstance());
  array->SetName(like->GetName());
  array->SetNumberOfComponents(like->GetNumberOfComponents());
  array->SetNumberOfTuples(values.rows());
  const bool integer = holdsIntegers(like);
  for (Eigen::Index i = 0; i < values.rows(); ++i)
  {
    for (int k = 0; k < like->GetNumberOfComponents(); ++k)
    {
      const double value = values(i, k);
      array->SetComponent(i, k, integer && std::isnan(value) ? -1.0 : value);
    }
  }
  return array;
}

/// The arrays of `data` to carry: the named ones it has, or all but the map's.
std::vector<vtkDataArray*> chosen(vtkDataSetAttributes* data, const std::vector<std::string>& names)
{
  std::vector<vtkDataArray*> arrays;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || !array->GetName() || isMapArray(array->GetName()))
    {
      continue;
    }
    if (names.empty() || std::find(names.begin(), names.end(), array->GetName()) != names.end())
    {
      arrays.push_back(array);
    }
  }
  return arrays;
}

/// A carried array keeps its role: the active scalars, vectors, normals or
/// texture coordinates (a textured source gives its texture to the target).
void keepRole(
  vtkDataSetAttributes* from, vtkDataArray* array, vtkDataSetAttributes* to, vtkDataArray* carried)
{
  for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
  {
    if (from->GetAttribute(role) == array)
    {
      to->SetActiveAttribute(carried->GetName(), role);
    }
  }
}

void requireNamedArraysExist(vtkPolyData* mesh, const std::vector<std::string>& names)
{
  for (const std::string& name : names)
  {
    if (!mesh->GetPointData()->GetArray(name.c_str()) &&
      !mesh->GetCellData()->GetArray(name.c_str()))
    {
      throw densecorr::Error("vtkDCAttributeTransfer: the mesh (input 0) has no numeric point "
                             "or cell array '" +
        name + "' to carry");
    }
  }
}
} // namespace

vtkDCAttributeTransfer::vtkDCAttributeTransfer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkDCAttributeTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return port == 0 || port == 1 ? 1 : 0;
}

void vtkDCAttributeTransfer::AddArrayName(const char* name)
{
  if (name &&
    std::find(this->ArrayNames.begin(), this->ArrayNames.end(), name) == this->ArrayNames.end())
  {
    this->ArrayNames.emplace_back(name);
    this->Modified();
  }
}

void vtkDCAttributeTransfer::ClearArrayNames()
{
  if (!this->ArrayNames.empty())
  {
    this->ArrayNames.clear();
    this->Modified();
  }
}

const char* vtkDCAttributeTransfer::GetArrayName(int i) const
{
  return i >= 0 && i < this->GetNumberOfArrayNames() ? this->ArrayNames[i].c_str() : "";
}

void vtkDCAttributeTransfer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* mapped = vtkPolyData::GetData(inputVector[1], 0);
  requireNamedArraysExist(input, this->ArrayNames);
  const densecorr::TriangleMesh from =
    densecorr::vtk::toTriangleMesh(input, "vtkDCAttributeTransfer's mesh (input 0)");
  const std::string what = "vtkDCAttributeTransfer's map (input 1)";
  const densecorr::MeshMap map =
    schema::readMeshMap(mapped, schema::mappedOnto(mapped, what), from.triangleCount(), what);
  const densecorr::Triangles toTriangles = densecorr::vtk::toTriangleMesh(mapped, what).triangles;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(mapped);
  for (vtkDataArray* array : chosen(input->GetPointData(), this->ArrayNames))
  {
    const auto rule = holdsIntegers(array) ? densecorr::TransferRule::NearestCorner
                                           : densecorr::TransferRule::Interpolate;
    const auto carried =
      arrayLike(array, densecorr::transferPointValues(from.triangles, valuesOf(array), map, rule));
    output->GetPointData()->AddArray(carried);
    keepRole(input->GetPointData(), array, output->GetPointData(), carried);
  }
  this->CheckAbortOrThrow();
  for (vtkDataArray* array : chosen(input->GetCellData(), this->ArrayNames))
  {
    const auto carried =
      arrayLike(array, densecorr::transferCellValues(from, valuesOf(array), toTriangles, map));
    output->GetCellData()->AddArray(carried);
    keepRole(input->GetCellData(), array, output->GetCellData(), carried);
  }
}

void vtkDCAttributeTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayNames:";
  for (const std::string& name : this->ArrayNames)
  {
    os << " " << name;
  }
  os << (this->ArrayNames.empty() ? " (all)\n" : "\n");
}
