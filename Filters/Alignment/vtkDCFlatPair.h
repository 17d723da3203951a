// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the alignment filters: a flattened source and target with their
// parts paired, read once from the two inputs.
#ifndef vtkDCFlatPair_h
#define vtkDCFlatPair_h

#include "vtkDCParts.h"

#include "densecorr/PartPairing.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace densecorr::vtk
{

/// One side: the mesh, its planar and 3-D points, landmarks and parts.
struct FlatSide
{
  std::string name;
  vtkSmartPointer<vtkPolyData> mesh;
  TriangleMesh triangles; ///< points are the planar ones at z = 0
  Points2 uv;
  Points positions;
  Indices landmark;
  std::vector<PartIndex> parts;

  /// Field array `name`, component 0, for part p.
  double partValue(const char* name, int p) const;
};

struct FlatPair
{
  FlatSide source;
  FlatSide target;
  PartPairing pairing;
  std::vector<std::string> landmarkNames;
};

/// Reads both inputs (as vtkDCABFFlattener and the later stages make them)
/// and pairs their parts; throws densecorr::Error naming the side at fault.
FlatPair readFlatPair(vtkPolyData* source, vtkPolyData* target);

/// The output for one side: a shallow copy of its input with `uv` as points.
vtkSmartPointer<vtkPolyData> withPlanarPoints(const FlatSide& side, const Points2& uv);

} // namespace densecorr::vtk

#endif
