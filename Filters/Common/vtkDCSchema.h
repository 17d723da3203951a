// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The contract between the stages: the names of the arrays each stage adds
 * to its output (docs/FORMATS.md, "Intermediate arrays", lists them with
 * their meaning), and one reader and one writer per stage output, so that a
 * name is spelled once and an input is checked once, with a message that
 * names the stage to run first. Not wrapped: Core types appear here.
 */
#ifndef vtkDCSchema_h
#define vtkDCSchema_h

#include "DenseCorrCommonModule.h"

#include "densecorr/CorrespondenceMap.h"
#include "densecorr/DeformByCages.h"
#include "densecorr/FlattenParts.h"
#include "densecorr/MarkupsLandmarks.h"
#include "densecorr/MeshMap.h"
#include "densecorr/PartPairing.h"
#include "densecorr/RefineMaps.h"
#include "densecorr/SegmentMesh.h"
#include "densecorr/TransferBoundaries.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

class vtkDataSet;
class vtkFieldData;
class vtkInformationVector;
class vtkPolyData;

namespace densecorr::vtk::schema
{

///@{
/// Stage 1, the segmented mesh: cell, point and field arrays.
inline constexpr char PartId[] = "PartId";
inline constexpr char InputCellId[] = "InputCellId";
inline constexpr char OriginalPointId[] = "OriginalPointId";
inline constexpr char InputBarycentric[] = "InputBarycentric";
inline constexpr char UncutPointId[] = "UncutPointId";
inline constexpr char LandmarkId[] = "LandmarkId";
inline constexpr char LandmarkNames[] = "LandmarkNames";
inline constexpr char PartLandmarks[] = "PartLandmarks";
inline constexpr char PartLandmarksOffsets[] = "PartLandmarksOffsets";
inline constexpr char PartEulerCharacteristic[] = "PartEulerCharacteristic";
inline constexpr char PartBoundaryLoops[] = "PartBoundaryLoops";
inline constexpr char PartGenus[] = "PartGenus";
inline constexpr char InputTriangles[] = "InputTriangles";
inline constexpr char InputPointCount[] = "InputPointCount";
inline constexpr char HoleFillStart[] = "HoleFillStart";
inline constexpr char FilledHoleEdges[] = "FilledHoleEdges";
///@}
///@{
/// Stage 1, the paths.
inline constexpr char FromLandmark[] = "FromLandmark";
inline constexpr char ToLandmark[] = "ToLandmark";
inline constexpr char Length[] = "Length";
inline constexpr char OpenPath[] = "OpenPath";
inline constexpr char ClosedPaths[] = "ClosedPaths";
inline constexpr char ClosedPathsOffsets[] = "ClosedPathsOffsets";
///@}
///@{
/// Landmarks as data (one mesh's; docs/FORMATS.md, "Landmarks as VTK
/// data"): point data with each point's name, and field data with the closed
/// paths as lists of point indices (ClosedPaths, ClosedPathsOffsets) and
/// the open paths alike (OpenPaths, OpenPathsOffsets).
inline constexpr char LandmarkName[] = "LandmarkName";
inline constexpr char OpenPaths[] = "OpenPaths";
inline constexpr char OpenPathsOffsets[] = "OpenPathsOffsets";
///@}
///@{
/// Stage 2, the flattening.
inline constexpr char Position3D[] = "Position3D";
inline constexpr char StretchL2[] = "StretchL2";
inline constexpr char StretchLinf[] = "StretchLinf";
inline constexpr char Flipped[] = "Flipped";
inline constexpr char PartStretchL2[] = "PartStretchL2";
inline constexpr char PartStretchLinf[] = "PartStretchLinf";
inline constexpr char PartAngleErrorMean[] = "PartAngleErrorMean";
inline constexpr char PartAngleErrorMax[] = "PartAngleErrorMax";
inline constexpr char PartSeconds[] = "PartSeconds";
inline constexpr char PartFlipped[] = "PartFlipped";
inline constexpr char PartDegenerate[] = "PartDegenerate";
inline constexpr char PartIterations[] = "PartIterations";
inline constexpr char PartConverged[] = "PartConverged";
inline constexpr char PartMethod[] = "PartMethod";
inline constexpr char PartNote[] = "PartNote";
///@}
///@{
/// Stage 3, the boundary transfer (both sides).
inline constexpr char PartGaveBoundary[] = "PartGaveBoundary";
inline constexpr char PartTransferFlipped[] = "PartTransferFlipped";
inline constexpr char PartTransferRepaired[] = "PartTransferRepaired";
inline constexpr char PartTransferLiftedEars[] = "PartTransferLiftedEars";
inline constexpr char PartTransferCommonDisk[] = "PartTransferCommonDisk";
inline constexpr char PartTransferUntangled[] = "PartTransferUntangled";
inline constexpr char PartTransferOpenedBoundary[] = "PartTransferOpenedBoundary";
inline constexpr char PartPartner[] = "PartPartner";
///@}
///@{
/// Stage 4, the cage deformer (source only).
inline constexpr char PartInteriorLandmarks[] = "PartInteriorLandmarks";
inline constexpr char PartCageVertices[] = "PartCageVertices";
inline constexpr char PartCageTriangles[] = "PartCageTriangles";
inline constexpr char PartCageSteinerVertices[] = "PartCageSteinerVertices";
inline constexpr char PartCageSplitTriangles[] = "PartCageSplitTriangles";
inline constexpr char PartCageSplitPoints[] = "PartCageSplitPoints";
inline constexpr char PartCageSteps[] = "PartCageSteps";
inline constexpr char PartCageFlipped[] = "PartCageFlipped";
inline constexpr char PartCageConverged[] = "PartCageConverged";
inline constexpr char PartLandmarkResidualBefore[] = "PartLandmarkResidualBefore";
inline constexpr char PartLandmarkResidualAfter[] = "PartLandmarkResidualAfter";
///@}
///@{
/// Stage 4b, the map refinement (source only): cell arrays, per part field
/// arrays, and the distortion figures per part (`Part` prefix, one tuple per
/// part) and for the whole mesh (no prefix, one tuple), each with a Before
/// and an After suffix.
inline constexpr char MapEnergy[] = "MapEnergy";
inline constexpr char MapLogAreaScale[] = "MapLogAreaScale";
inline constexpr char MapConformalDistortion[] = "MapConformalDistortion";
inline constexpr char PartRefined[] = "PartRefined";
inline constexpr char PartRefinementIterations[] = "PartRefinementIterations";
inline constexpr char PartRefinementSeconds[] = "PartRefinementSeconds";
inline constexpr char PartPrefix[] = "Part";
inline constexpr char MapAreaDistortionMean[] = "MapAreaDistortionMean";
inline constexpr char MapAreaDistortionP90[] = "MapAreaDistortionP90";
inline constexpr char MapConformalDistortionMean[] = "MapConformalDistortionMean";
inline constexpr char MapConformalDistortionP90[] = "MapConformalDistortionP90";
inline constexpr char BeforeSuffix[] = "Before";
inline constexpr char AfterSuffix[] = "After";
///@}
///@{
/// Stage 5, the public map (docs/FORMATS.md): point arrays named after the
/// other side ("Target" on the source's output, "Source" on the target's),
/// and the extraction's counts.
inline constexpr char CellIdSuffix[] = "CellId";
inline constexpr char BarycentricSuffix[] = "Barycentric";
inline constexpr char PointSuffix[] = "Point";
inline constexpr char LocatedPointCount[] = "LocatedPointCount";
inline constexpr char LandmarkPointCount[] = "LandmarkPointCount";
inline constexpr char ClosestPointCount[] = "ClosestPointCount";
inline constexpr char BoundaryPointCount[] = "BoundaryPointCount";
inline constexpr char OffPatchPointCount[] = "OffPatchPointCount";
inline constexpr char MaxOutsideDistance[] = "MaxOutsideDistance";
///@}

/// Fills `output` with one mesh's landmarks: a point and a vertex cell each,
/// their names, and the closed and open paths.
DENSECORRCOMMON_EXPORT void writeLandmarkSet(const MeshLandmarks& landmarks, vtkPolyData* output);

/// The landmarks of one mesh from a point set (writeLandmarkSet()'s output,
/// or any points with a LandmarkName point array, e.g. picked points), checked
/// by checkMeshLandmarks(); `what` names it in messages.
DENSECORRCOMMON_EXPORT MeshLandmarks readLandmarkSet(vtkDataSet* points, const std::string& what);

/// The landmarks on input `port` of a filter, or none when nothing is
/// connected there; `what` names the port in messages.
DENSECORRCOMMON_EXPORT std::optional<MeshLandmarks> readLandmarkPort(
  vtkInformationVector** inputVector, int port, const std::string& what);

/// Adds stage 1's arrays to `segmented` (which has the segmentation's points
/// and triangles) and fills `paths` with its geodesics.
DENSECORRCOMMON_EXPORT void writeSegmentation(
  const Segmentation& segmentation, vtkPolyData* segmented, vtkPolyData* paths);

/// The part of each triangle of `mesh` (PartId, range-checked before use):
/// all 0 without a PartId array, so that any mesh is one part.
DENSECORRCOMMON_EXPORT Indices readPartIds(vtkPolyData* mesh);

/// The segmented mesh on `mesh` (triangulated in order): stage 1's arrays,
/// and also stage 2's when `flattened` (planar points, Position3D, the parts'
/// stretch). Throws densecorr::Error naming `what`, the array and the stage
/// to run first.
DENSECORRCOMMON_EXPORT SegmentedMesh readSegmentedMesh(
  vtkPolyData* mesh, const std::string& what, bool flattened);

/// Both sides of a two-mesh stage, read as readSegmentedMesh reads them
/// (`flattened` for each), and their parts paired (pairParts).
struct SegmentedPair
{
  SegmentedMesh source;
  SegmentedMesh target;
  PartPairing pairing;
};

/// Throws, besides what readSegmentedMesh and pairParts throw, when the
/// sides were cut with different landmarks. The names are for messages.
DENSECORRCOMMON_EXPORT SegmentedPair readSegmentedPair(vtkPolyData* source, vtkPolyData* target,
  const std::string& sourceName, const std::string& targetName);

/// The two inputs of a two-mesh stage (ports 0 and 1), triangulated in
/// order, and what readSegmentedPair reads of them (both flattened).
struct PairInputs
{
  vtkSmartPointer<vtkPolyData> sourceInput;
  vtkSmartPointer<vtkPolyData> targetInput;
  SegmentedPair segmented;
};

DENSECORRCOMMON_EXPORT PairInputs readPairInputs(vtkInformationVector** inputVector);

/// Per part, the names of its landmarks (PartLandmarks).
DENSECORRCOMMON_EXPORT std::vector<std::vector<std::string>> readPartLandmarks(vtkFieldData* field);

/// Stage 2's arrays on `output`, which has the input's cells: the planar
/// points, Position3D (`position`), the faces' stretch and flips, the parts' table.
DENSECORRCOMMON_EXPORT void writeFlattening(
  const FlattenedParts& flattening, const Points& position, vtkPolyData* output);

/// Stage 3's table on one side.
DENSECORRCOMMON_EXPORT void writeBoundaryTransfer(
  const BoundaryTransferTable& table, vtkFieldData* field);

/// Stage 4's table on the source.
DENSECORRCOMMON_EXPORT void writeCageTable(const CageTable& table, vtkFieldData* field);

/// The names of the figures of densecorr::MapDistortion, as above.
struct DistortionFigure
{
  const char* name;
  double MapDistortion::*value;
};
inline constexpr DistortionFigure distortionFigures[] = {{MapEnergy, &MapDistortion::energy},
  {MapAreaDistortionMean, &MapDistortion::areaMean},
  {MapAreaDistortionP90, &MapDistortion::areaP90},
  {MapConformalDistortionMean, &MapDistortion::conformalMean},
  {MapConformalDistortionP90, &MapDistortion::conformalP90}};

/// Stage 4b's arrays on the source.
DENSECORRCOMMON_EXPORT void writeMapRefinement(const RefineMapsResult& result, vtkPolyData* output);

/// The planar points of `mesh` on `output`, and, when `withStageArrays`,
/// every array of stages 1 and 2 that a point or triangle has (for a mesh
/// whose points and triangles changed: the cage's splits).
DENSECORRCOMMON_EXPORT void writeSegmentedMesh(
  const SegmentedMesh& mesh, vtkPolyData* output, bool withStageArrays);

/// The map stored on `polyData` towards the `other` side: point arrays
/// `<other>CellId` (1 component), `<other>Barycentric` and `<other>Point`
/// (3 components), one tuple per point; other is "Target" or "Source".
/// Throws densecorr::Error naming `what` when an array is missing or
/// misshapen, or a cell id is outside [-1, otherTriangles).
DENSECORRCOMMON_EXPORT MeshMap readMeshMap(
  vtkPolyData* polyData, const std::string& other, int otherTriangles, const std::string& what);

/// Which side a mapping file maps onto, "Target" or "Source": the prefix of
/// the one `<other>CellId` point array it has. Throws densecorr::Error naming
/// `what` when it has neither or both.
DENSECORRCOMMON_EXPORT std::string mappedOnto(vtkPolyData* polyData, const std::string& what);

/// `mesh` with `map` as those three point arrays: a FORMATS.md mapping file.
DENSECORRCOMMON_EXPORT vtkSmartPointer<vtkPolyData> mappingPolyData(
  const TriangleMesh& mesh, const MeshMap& map, const std::string& other);

/// Stage 5's field arrays: the counts of a map (PointMap).
DENSECORRCOMMON_EXPORT void writeMapCounts(const PointMap& map, vtkFieldData* field);

} // namespace densecorr::vtk::schema

#endif
