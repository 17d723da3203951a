// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The dense correspondence files of FORMATS.md (source_to_target.vtp,
 * target_to_source.vtp) as Core's MeshMap, and back. Not wrapped: Eigen
 * types appear here.
 */
#ifndef vtkDCMeshMap_h
#define vtkDCMeshMap_h

#include "DenseCorrEvaluationModule.h"

#include "densecorr/Isopoints.h"
#include "densecorr/Mesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace densecorr::vtk
{

/// The map stored on `polyData` towards the `other` side: point arrays
/// `<other>CellId` (1 component), `<other>Barycentric` and `<other>Point`
/// (3 components), one tuple per point; other is "Target" or "Source".
/// Throws densecorr::Error naming `what` when an array is missing or
/// misshapen, or a cell id is outside [-1, otherTriangles).
DENSECORREVALUATION_EXPORT MeshMap readMeshMap(
  vtkPolyData* polyData, const std::string& other, int otherTriangles, const std::string& what);

/// `mesh` with `map` as those three point arrays: a FORMATS.md mapping file.
DENSECORREVALUATION_EXPORT vtkSmartPointer<vtkPolyData> mappingPolyData(
  const TriangleMesh& mesh, const MeshMap& map, const std::string& other);

} // namespace densecorr::vtk

#endif
