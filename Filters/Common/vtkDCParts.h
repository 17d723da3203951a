// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The parts of a segmented mesh (cell array PartId) as meshes of their own,
 * for the stages that work part by part. Not wrapped.
 */
#ifndef vtkDCParts_h
#define vtkDCParts_h

#include "DenseCorrCommonModule.h"

#include "densecorr/Mesh.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace densecorr::vtk
{

/// Per part, the ids of its triangles; a mesh without PartId is one part.
/// Throws densecorr::Error for negative ids or parts without triangles.
DENSECORRCOMMON_EXPORT std::vector<std::vector<int>> trianglesOfParts(vtkPolyData* mesh);

/// One part with its points renumbered in order of first use.
struct PartIndex
{
  /// #F_part by 3 local triangles.
  Triangles triangles;
  /// #V_part: the whole mesh's point id of each local point.
  std::vector<int> globalPoint;

  /// The rows of `perPoint` (one per point of the whole mesh) for this part.
  template <typename Matrix>
  Matrix gather(const Matrix& perPoint) const
  {
    Matrix local(static_cast<Eigen::Index>(globalPoint.size()), perPoint.cols());
    for (std::size_t v = 0; v < globalPoint.size(); ++v)
    {
      local.row(static_cast<Eigen::Index>(v)) = perPoint.row(globalPoint[v]);
    }
    return local;
  }
  /// Writes this part's rows back into `perPoint`.
  template <typename Matrix>
  void scatter(const Matrix& local, Matrix& perPoint) const
  {
    for (std::size_t v = 0; v < globalPoint.size(); ++v)
    {
      perPoint.row(globalPoint[v]) = local.row(static_cast<Eigen::Index>(v));
    }
  }
};

DENSECORRCOMMON_EXPORT PartIndex indexPart(
  const Triangles& whole, int pointCount, const std::vector<int>& triangles);

/// The planar positions (x, y of the points) and the 3-D ones (point array
/// Position3D) of a flattened mesh; throws naming `what` without Position3D.
DENSECORRCOMMON_EXPORT Points2 planarPoints(vtkPolyData* mesh);
DENSECORRCOMMON_EXPORT Points positions3D(vtkPolyData* mesh, const std::string& what);

/// A copy of `mesh` (arrays shared) whose points are `uv` at z = 0.
DENSECORRCOMMON_EXPORT void setPlanarPoints(vtkPolyData* mesh, const Points2& uv);

} // namespace densecorr::vtk

#endif
