// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCPathCutter
 * @brief   cuts a mesh along closed geodesic paths into disk-like parts
 *
 * Stage 1 of densecorr. Reads the landmarks and closed paths of a
 * `*.landmarks.json` file (FORMATS.md) for one side of the pair, or takes
 * this mesh's landmarks as data on input 1 (vtkDCLandmarkReader,
 * vtkDCPickedLandmarks), makes every
 * landmark a vertex, joins consecutive landmarks of each path by a geodesic,
 * splits the triangles the geodesics cross and cuts the mesh along them. A
 * geodesic that would touch another (the two out to a fingertip or hoof and
 * back, up the same side of the limb) is routed round it, and a warning says
 * so; paths that cross away from landmarks fail the update.
 *
 * Output 0, the segmented mesh:
 * - cell data `PartId` (the part of each triangle) and `InputCellId` (the
 *   input triangle that contains it), plus the input's cell data;
 * - point data `OriginalPointId` (input point, -1 for points the cut added),
 *   `InputCellId` and `InputBarycentric` (where every point lies on the
 *   input), `UncutPointId` (the copies of one seam point share it),
 *   `LandmarkId` (-1 off landmarks), plus the input's point data
 *   interpolated;
 * - field data `LandmarkNames`, and per part `PartLandmarks`,
 *   `PartEulerCharacteristic`, `PartBoundaryLoops`, `PartGenus`; and the
 *   input mesh's triangles `InputTriangles` (3 components) and
 *   `InputPointCount`, so that later stages can speak of the input mesh;
 *   `HoleFillStart` (2 components: the first point and triangle of the hole
 *   patches, the input's counts when none was filled) and `FilledHoleEdges`
 *   (boundary edges round each hole filled).
 *
 * Holes (FillHoles, on by default): a mesh with boundary loops, such as a
 * scan, cannot be cut into disks along closed paths. Each loop is closed
 * first with a refined, faired patch (all loops when the file has closed
 * paths, all but the longest when it has none: a disk keeps its rim). The
 * patches' points and triangles come after the input's in InputTriangles
 * and the output, with InputCellId at or beyond the input's triangle count;
 * later stages map them along, and the correspondence extractor keeps the
 * map off them. A warning names the holes filled. Connected components that
 * hold no landmark (a scan's debris) are left out of the cut, with a
 * warning: their points are used by no output triangle and stay unmapped.
 *
 * Output 1, the paths: one polyline per segment with cell data
 * `FromLandmark`, `ToLandmark`, `Length` and `ClosedPaths`.
 *
 * Input points keep their ids: point i of the input is point i of output 0.
 */
#ifndef vtkDCPathCutter_h
#define vtkDCPathCutter_h

#include "DenseCorrSegmentationModule.h"
#include "vtkDCAlgorithm.h"

#include <memory>

namespace densecorr
{
struct LandmarkFile;
}

class DENSECORRSEGMENTATION_EXPORT vtkDCPathCutter : public vtkDCAlgorithm
{
public:
  static vtkDCPathCutter* New();
  vtkTypeMacro(vtkDCPathCutter, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The `*.landmarks.json` file with the landmarks and closed paths. The
  /// landmarks may instead come as data on input 1 (vtkDCLandmarkReader's
  /// or vtkDCPickedLandmarks' output: this mesh's landmarks, whichever
  /// Side), which is then used in place of the file.
  vtkSetStringMacro(LandmarkFileName);
  vtkGetStringMacro(LandmarkFileName);
  ///@}

  ///@{
  /// This mesh's landmarks as data (input 1), in place of LandmarkFileName.
  void SetLandmarksConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetLandmarksData(vtkDataObject* landmarks) { this->SetInputData(1, landmarks); }
  ///@}

#ifndef __VTK_WRAP__
  /// The landmarks as data instead of a file (C++: e.g. files per mesh,
  /// paired by densecorr::readLandmarkPair); used in place of
  /// LandmarkFileName while set, nullptr to read the file again.
  void SetLandmarks(std::shared_ptr<const densecorr::LandmarkFile> landmarks);
#endif

  enum SideType
  {
    SOURCE = 0,
    TARGET = 1
  };
  ///@{
  /// Which side of the landmark file the input mesh is (default SOURCE).
  vtkSetClampMacro(Side, int, SOURCE, TARGET);
  vtkGetMacro(Side, int);
  void SetSideToSource()
  {
    this->SetSide(SOURCE);
  }
  void SetSideToTarget()
  {
    this->SetSide(TARGET);
  }
  ///@}

  enum GeodesicMethodType
  {
    EDGE_DIJKSTRA = 0,
    SMOOTH = 1
  };
  ///@{
  /// How landmarks are joined: SMOOTH geodesics that cross triangles (the
  /// default), or EDGE_DIJKSTRA shortest paths along mesh edges.
  vtkSetClampMacro(GeodesicMethod, int, EDGE_DIJKSTRA, SMOOTH);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToSmooth()
  {
    this->SetGeodesicMethod(SMOOTH);
  }
  void SetGeodesicMethodToEdgeDijkstra()
  {
    this->SetGeodesicMethod(EDGE_DIJKSTRA);
  }
  ///@}

  ///@{
  /// Keep parts that are not topological disks with a warning instead of
  /// failing (default off).
  vtkSetMacro(AllowNonDiskParts, bool);
  vtkGetMacro(AllowNonDiskParts, bool);
  vtkBooleanMacro(AllowNonDiskParts, bool);
  ///@}

  ///@{
  /// Close the mesh's holes before cutting (default on; see above).
  vtkSetMacro(FillHoles, bool);
  vtkGetMacro(FillHoles, bool);
  vtkBooleanMacro(FillHoles, bool);
  ///@}

  ///@{
  /// Barycentric distance below which a landmark reuses a vertex or lies on
  /// an edge instead of splitting a triangle (default 1e-3).
  vtkSetClampMacro(Snap, double, 0.0, 0.3);
  vtkGetMacro(Snap, double);
  ///@}

  /// The segmented mesh and the paths.
  vtkPolyData* GetPaths();

  vtkDCPathCutter(const vtkDCPathCutter&) = delete;
  void operator=(const vtkDCPathCutter&) = delete;

protected:
  vtkDCPathCutter();
  ~vtkDCPathCutter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
#ifndef __VTK_WRAP__
  /// The landmarks: input 1's, else those of SetLandmarks(), else the file's.
  densecorr::LandmarkFile ReadLandmarks(vtkInformationVector** inputVector) const;
#endif

  char* LandmarkFileName = nullptr;
#ifndef __VTK_WRAP__
  std::shared_ptr<const densecorr::LandmarkFile> Landmarks;
#endif
  int Side = SOURCE;
  int GeodesicMethod = SMOOTH;
  bool AllowNonDiskParts = false;
  bool FillHoles = true;
  double Snap = 1e-3;
};

#endif
