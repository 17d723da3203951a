// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/SegmentMesh.h"

#include "densecorr/MeshToCut.h"

#include <sstream>

namespace densecorr
{

namespace
{
std::vector<std::string> preparationWarnings(const MeshToCut& prepared, const std::string& meshName)
{
  std::vector<std::string> warnings;
  if (prepared.droppedComponents > 0)
  {
    warnings.push_back(meshName + ": " + std::to_string(prepared.droppedComponents) +
      " connected components hold no landmark (" + std::to_string(prepared.droppedTriangles) +
      " triangles): they are left out, their points unmapped");
  }
  if (!prepared.holeEdges.empty())
  {
    std::ostringstream edges;
    for (const int count : prepared.holeEdges)
    {
      edges << (edges.tellp() > 0 ? ", " : "") << count;
    }
    warnings.push_back(meshName + ": filled " + std::to_string(prepared.holeEdges.size()) +
      " holes (boundary loops of " + edges.str() +
      " edges) so that the paths cut it into disks; nothing maps onto the patches");
  }
  return warnings;
}
} // namespace

Segmentation segmentMesh(const TriangleMesh& mesh, const CutInput& input,
  const SegmentOptions& options, const std::string& meshName)
{
  const MeshToCut prepared = meshToCut(mesh, input, options.fillHoles);
  Segmentation result;
  result.warnings = preparationWarnings(prepared, meshName);
  CutResult cut = cutAlongPaths(prepared.mesh, prepared.landmarks, options.cut, meshName);
  carryToInput(prepared, cut);
  result.warnings.insert(result.warnings.end(), cut.warnings.begin(), cut.warnings.end());

  SegmentedMesh& segmented = result.mesh;
  segmented.position = std::move(cut.mesh.points);
  segmented.triangles = std::move(cut.mesh.triangles);
  segmented.partOfTriangle = std::move(cut.partOfTriangle);
  segmented.inputTriangleOfTriangle = std::move(cut.inputTriangleOfTriangle);
  segmented.originalPoint = std::move(cut.originalPoint);
  segmented.inputTriangleOfPoint = std::move(cut.inputTriangle);
  segmented.inputBarycentric = std::move(cut.inputBarycentric);
  segmented.uncutPoint = std::move(cut.uncutPoint);
  segmented.landmarkOfPoint = std::move(cut.landmarkOfPoint);
  segmented.landmarkNames = input.names;
  segmented.inputTriangles = prepared.triangles;
  segmented.inputPoints = prepared.mesh.vertexCount();
  segmented.ownPoints = prepared.inputPoints;
  segmented.patchStart = prepared.inputTriangles;
  result.parts = std::move(cut.parts);
  result.segments = std::move(cut.segments);
  result.holeEdges = prepared.holeEdges;
  return result;
}

} // namespace densecorr
