// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Conversions between vtkPolyData and densecorr's Core types, shared by every
 * densecorr filter. Not wrapped: Eigen types appear here.
 */
#ifndef vtkDCPolyDataConversion_h
#define vtkDCPolyDataConversion_h

#include "DenseCorrCommonModule.h"

#include "densecorr/Mesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataArray;
class vtkDoubleArray;
class vtkIdTypeArray;
class vtkIntArray;
class vtkPolyData;

namespace densecorr::vtk
{

/// The triangle mesh of `polyData`, which must hold only triangles (use
/// triangulateInOrder() first). Throws densecorr::Error naming `what`.
DENSECORRCOMMON_EXPORT TriangleMesh toTriangleMesh(vtkPolyData* polyData, const std::string& what);

/// A vtkPolyData with the points and triangles of `mesh` (z = 0 for 2-D points).
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkPolyData> toPolyData(
  const Points2& points, const Triangles& triangles);

/// A copy of `polyData` whose polygons are fans from their first corner and
/// whose strips are split, in order (FORMATS.md); point data is kept and each
/// polygon's cell data goes to its triangles. Vertices and lines are dropped.
/// The points and point data are shared with `polyData`, and so are the
/// triangles and cell data when it holds triangles only.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkPolyData> triangulateInOrder(vtkPolyData* polyData);

/// Writes `polyData` as XML .vtp in binary inline mode (appended mode cannot
/// be read back by ParaView 5.11's VTK on Debian 12). Throws on failure,
/// naming `shownName` (the name a user knows, where fileName is a
/// temporary; fileName when empty) and the system's reason.
DENSECORRCOMMON_EXPORT void writePolyData(
  vtkPolyData* polyData, const std::string& fileName, const std::string& shownName = "");

/// Reads any mesh format densecorr supports, triangulated in order; throws
/// densecorr::Error naming the file on failure.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkPolyData> readMesh(const std::string& fileName);

/// The planar positions of a flattened mesh: x and y of its points.
DENSECORRCOMMON_EXPORT Points2 planarPoints(vtkPolyData* mesh);

/// Sets the points of `mesh` to `uv` at z = 0.
DENSECORRCOMMON_EXPORT void setPlanarPoints(vtkPolyData* mesh, const Points2& uv);

/// The values of a one-component integer array as a vector.
DENSECORRCOMMON_EXPORT Indices toIndices(vtkDataArray* array);

/// The tuples of a three-component array as triangles (rows of point ids).
DENSECORRCOMMON_EXPORT Triangles toTriangles(vtkDataArray* array);

/// A named vtkIdTypeArray with one component per entry of `values`.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkIdTypeArray> idArray(
  const char* name, const Indices& values);
/// A named vtkIdTypeArray with three components, one tuple per triangle.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkIdTypeArray> triangleArray(
  const char* name, const Triangles& triangles);
/// A named vtkIntArray with one component per entry of `values`.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkIntArray> intArray(
  const char* name, const Indices& values);
/// A named vtkDoubleArray with one tuple per row of `values`.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkDoubleArray> doubleArray(
  const char* name, const Eigen::MatrixXd& values);

} // namespace densecorr::vtk

#endif
