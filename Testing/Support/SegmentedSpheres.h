// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL's sphere and ellipsoid taken through the Core stages one at a time,
// for the tests of each stage's whole-mesh function.
#ifndef SegmentedSpheres_h
#define SegmentedSpheres_h

#include "DenseCorrTestData.h"

#include "densecorr/FlattenParts.h"
#include "densecorr/SegmentMesh.h"

namespace densecorr::testing
{

/// Stage 1 of one side of the sphere -> ellipsoid pair (two hemispheres,
/// each with a pole landmark inside).
inline Segmentation segmentedSphere(Side side)
{
  const TriangleMesh mesh = cgalMesh(side == Side::Source ? "sphere" : "ellipsoid");
  const auto file = readLandmarks(testingDataPath("sphere_ellipsoid.landmarks.json"));
  return segmentMesh(mesh, makeCutInput(file, side, mesh, "mesh"));
}

/// Stages 1 and 2, with the planar positions and the parts' stretch set as
/// mapPair sets them.
inline SegmentedMesh flattenedSphere(Side side)
{
  SegmentedMesh mesh = segmentedSphere(side).mesh;
  applyFlattening(flattenParts(mesh.position, mesh.triangles, mesh.partOfTriangle), mesh);
  return mesh;
}

} // namespace densecorr::testing

#endif
