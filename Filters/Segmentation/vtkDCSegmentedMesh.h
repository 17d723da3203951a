// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Reading the arrays vtkDCPathCutter attaches to a segmented mesh, for the
 * stages and apps that work on its parts. Not wrapped.
 */
#ifndef vtkDCSegmentedMesh_h
#define vtkDCSegmentedMesh_h

#include "DenseCorrSegmentationModule.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace densecorr::vtk
{

/// Per part (PartId), the landmark indices (LandmarkId) it holds, ascending.
/// Throws densecorr::Error naming `what` when the arrays are missing.
DENSECORRSEGMENTATION_EXPORT std::vector<std::vector<int>> partLandmarkSets(
  vtkPolyData* segmented, const std::string& what);

/// The landmark names (field data LandmarkNames).
DENSECORRSEGMENTATION_EXPORT std::vector<std::string> landmarkNames(
  vtkPolyData* segmented, const std::string& what);

} // namespace densecorr::vtk

#endif
