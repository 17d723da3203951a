// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCAttributeTransfer.h"

#include "vtkDCMeshReader.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/MapTransfer.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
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

/// A new array named and shaped like `like` holding `values`: of its type,
/// or of doubles where a blend would be rounded (texture coordinates of an
/// integer type: never labels); NaN rows become -1 in an integer array.
vtkSmartPointer<vtkDataArray> arrayLike(
  vtkDataArray* like, const Eigen::MatrixXd& values, bool blended)
{
  vtkSmartPointer<vtkDataArray> array = blended && holdsIntegers(like)
    ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkDoubleArray>::New())
    : vtkSmartPointer<vtkDataArray>::Take(like->NewInstance());
  array->SetName(like->GetName());
  array->SetNumberOfComponents(like->GetNumberOfComponents());
  array->SetNumberOfTuples(values.rows());
  const bool integer = holdsIntegers(array);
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

/// The point arrays to carry: the texture coordinates when asked for, with
/// the named arrays (none named: only them); else `chosen`'s.
std::vector<vtkDataArray*> chosenPointArrays(
  vtkPointData* data, const std::vector<std::string>& names, bool textureCoordinates)
{
  if (!textureCoordinates)
  {
    return chosen(data, names);
  }
  std::vector<vtkDataArray*> arrays;
  if (!names.empty())
  {
    arrays = chosen(data, names);
  }
  if (std::find(arrays.begin(), arrays.end(), data->GetTCoords()) == arrays.end())
  {
    arrays.push_back(data->GetTCoords());
  }
  return arrays;
}

/// Texture coordinates asked for must be there; where a reader said why
/// they are not (an .obj with a texture seam), the error says it too.
void requireTextureCoordinates(vtkPolyData* mesh)
{
  if (mesh->GetPointData()->GetTCoords())
  {
    return;
  }
  std::string message = "vtkDCAttributeTransfer: the mesh (input 0) has no texture coordinates "
                        "(point TCoords) to carry";
  auto* why = vtkStringArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray(vtkDCMeshReader::GetTextureCoordinatesProblemName()));
  if (why && why->GetNumberOfValues() > 0)
  {
    message += ": " + why->GetValue(0);
  }
  throw densecorr::Error(message);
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

/// Carries the point arrays of `from` chosen by `names` and
/// `textureCoordinates` (chosenPointArrays) into `to` through `map`.
void carryPointArrays(vtkPointData* from, const std::vector<std::string>& names,
  bool textureCoordinates, const densecorr::Triangles& triangles, const densecorr::MeshMap& map,
  vtkPointData* to)
{
  vtkDataArray* tcoords = from->GetTCoords();
  for (vtkDataArray* array : chosenPointArrays(from, names, textureCoordinates))
  {
    // Texture coordinates are a position in the texture, never labels.
    const auto rule = holdsIntegers(array) && array != tcoords
      ? densecorr::TransferRule::NearestCorner
      : densecorr::TransferRule::Interpolate;
    const auto carried =
      arrayLike(array, densecorr::transferPointValues(triangles, valuesOf(array), map, rule),
        rule == densecorr::TransferRule::Interpolate);
    to->AddArray(carried);
    keepRole(from, array, to, carried);
    if (array == tcoords)
    {
      // By the array, not its name: texture coordinates may have none.
      to->SetTCoords(carried);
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
  if (this->TransferTextureCoordinates)
  {
    requireTextureCoordinates(input);
  }
  const densecorr::TriangleMesh from =
    densecorr::vtk::toTriangleMesh(input, "vtkDCAttributeTransfer's mesh (input 0)");
  const std::string what = "vtkDCAttributeTransfer's map (input 1)";
  const densecorr::MeshMap map =
    schema::readMeshMap(mapped, schema::mappedOnto(mapped, what), from.triangleCount(), what);
  const densecorr::Triangles toTriangles = densecorr::vtk::toTriangleMesh(mapped, what).triangles;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(mapped);
  carryPointArrays(input->GetPointData(), this->ArrayNames, this->TransferTextureCoordinates,
    from.triangles, map, output->GetPointData());
  this->CheckAbortOrThrow();
  // Texture coordinates alone (none named) are only the point TCoords.
  if (this->TransferTextureCoordinates && this->ArrayNames.empty())
  {
    return;
  }
  for (vtkDataArray* array : chosen(input->GetCellData(), this->ArrayNames))
  {
    const auto carried = arrayLike(
      array, densecorr::transferCellValues(from, valuesOf(array), toTriangles, map), false);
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
  os << (this->ArrayNames.empty() ? (this->TransferTextureCoordinates ? " (none)\n" : " (all)\n")
                                  : "\n");
  os << indent
     << "TransferTextureCoordinates: " << (this->TransferTextureCoordinates ? "on" : "off") << "\n";
}
