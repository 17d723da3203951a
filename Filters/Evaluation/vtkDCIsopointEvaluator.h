// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCIsopointEvaluator
 * @brief   isopoint error of a dense correspondence, and its error against ground truth
 *
 * Stage 6 of densecorr (docs/METHOD.md). Input 0 is `source_to_target`,
 * input 1 `target_to_source`, as `densecorr map` writes them (FORMATS.md):
 * each mesh with the point arrays TargetCellId / TargetBarycentric /
 * TargetPoint (source) and SourceCellId / SourceBarycentric / SourcePoint
 * (target).
 *
 * On the source, the geodesic distance from the seed (DistanceMethod) gives
 * NumberOfIsocurves isocurves at levels k max / (n + 1), k = 1 .. n. Their
 * isopoints (edge crossings, or vertices on a level) are carried to the
 * target: a vertex through the map, an edge point by blending the images of
 * its edge's ends at the same ratio and projecting onto the target. The
 * deformed target has each target vertex at its image on the source; the
 * isopoint error is the distance between a source isopoint and its carried
 * point's position on the deformed target.
 *
 * The seed: SeedVertex when >= 0; otherwise the source location of the
 * landmark SeedLandmark of LandmarkFileName (the file's first landmark when
 * SeedLandmark is empty); with neither, vertex 0.
 *
 * With GroundTruthFileName (docs/FORMATS.md), Kim et al. 2011's error of
 * each sampled source vertex: exact geodesic distance on the target between
 * its image and its true point, over sqrt(target area).
 *
 * Outputs:
 * 0. source isopoints: vertices with point data `IsopointError`, `Isocurve`;
 *    field data (the summary) `IsocurveLevels`, `IsopointErrorMean`,
 *    `IsopointErrorMedian`, `IsopointErrorMax`, `SourceArea`, `SeedPoint`
 *    and, with ground truth, `GroundTruthErrorMean`, `GroundTruthErrorMedian`,
 *    `GroundTruthErrorP90`, `GroundTruthErrorMax`, `GroundTruthWithin`
 *    (fractions within 0.025, 0.05, 0.10), `GroundTruthSampleCount`.
 * 1. target isopoints on the target: the same point data plus `TargetCellId`
 *    and `TargetBarycentric`.
 * 2. the deformed target: target triangles, points at their images on the
 *    source; point data `TargetPosition` (the original points) and
 *    `VertexColor` (the source's position colouring carried through the map).
 * 3. the deformed source: source triangles, points at their images on the
 *    target; point data `VertexColor` (RGB from the position in the source's
 *    bounding box), `SeedDistance` and, with ground truth, `GroundTruthError`
 *    (NaN at vertices not sampled).
 */
#ifndef vtkDCIsopointEvaluator_h
#define vtkDCIsopointEvaluator_h

#include "DenseCorrEvaluationModule.h"
#include "vtkDCAlgorithm.h"

#include <optional>

namespace densecorr
{
struct LandmarkFile;
struct SurfacePoint;
struct TriangleMesh;
} // namespace densecorr

class DENSECORREVALUATION_EXPORT vtkDCIsopointEvaluator : public vtkDCAlgorithm
{
public:
  static vtkDCIsopointEvaluator* New();
  vtkTypeMacro(vtkDCIsopointEvaluator, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The landmark file (FORMATS.md) that names the seed; empty: none. The
  /// source mesh's landmarks may instead come as data on input 2
  /// (vtkDCLandmarkReader, vtkDCPickedLandmarks), used in place of the file.
  vtkSetStringMacro(LandmarkFileName);
  vtkGetStringMacro(LandmarkFileName);
  ///@}

  ///@{
  /// The source's landmarks as data (input 2), in place of LandmarkFileName.
  void SetSourceLandmarksConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetSourceLandmarksData(vtkDataObject* landmarks) { this->SetInputData(2, landmarks); }
  ///@}

  ///@{
  /// The landmark whose source location is the seed; empty: the file's first.
  vtkSetStringMacro(SeedLandmark);
  vtkGetStringMacro(SeedLandmark);
  ///@}

  ///@{
  /// A source vertex as the seed, overriding the landmark (default -1: none).
  vtkSetClampMacro(SeedVertex, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(SeedVertex, vtkIdType);
  ///@}

  ///@{
  /// How many isocurves (default 10).
  vtkSetClampMacro(NumberOfIsocurves, int, 1, 1000);
  vtkGetMacro(NumberOfIsocurves, int);
  ///@}

  enum DistanceMethodType
  {
    AUTOMATIC = 0, ///< exact up to 20000 triangles, heat beyond
    EXACT = 1,     ///< CGAL's exact polyhedral geodesics
    HEAT = 2       ///< CGAL's heat method (intrinsic Delaunay)
  };
  ///@{
  /// How the source's distance field is computed (default AUTOMATIC).
  vtkSetClampMacro(DistanceMethod, int, AUTOMATIC, HEAT);
  vtkGetMacro(DistanceMethod, int);
  void SetDistanceMethodToAutomatic() { this->SetDistanceMethod(AUTOMATIC); }
  void SetDistanceMethodToExact() { this->SetDistanceMethod(EXACT); }
  void SetDistanceMethodToHeat() { this->SetDistanceMethod(HEAT); }
  ///@}

  ///@{
  /// The ground-truth CSV (docs/FORMATS.md); empty: no ground truth.
  vtkSetStringMacro(GroundTruthFileName);
  vtkGetStringMacro(GroundTruthFileName);
  ///@}

  ///@{
  /// Source vertices measured against ground truth at most, sampled
  /// reproducibly beyond that (default 1000; 0: all). Each costs one exact
  /// geodesic search on the target, over a patch as large as the error.
  vtkSetClampMacro(GroundTruthSampleSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(GroundTruthSampleSize, int);
  ///@}

  vtkDCIsopointEvaluator(const vtkDCIsopointEvaluator&) = delete;
  void operator=(const vtkDCIsopointEvaluator&) = delete;

protected:
  vtkDCIsopointEvaluator();
  ~vtkDCIsopointEvaluator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
#ifndef __VTK_WRAP__
  /// The landmarks that name the seed: input 2's, else the file's, else none.
  std::optional<densecorr::LandmarkFile> SeedLandmarks(vtkInformationVector** inputVector) const;
  /// The seed on the source, from SeedVertex or the landmarks.
  densecorr::SurfacePoint Seed(
    const densecorr::TriangleMesh& source, vtkInformationVector** inputVector) const;
#endif

  char* LandmarkFileName = nullptr;
  char* SeedLandmark = nullptr;
  vtkIdType SeedVertex = -1;
  int NumberOfIsocurves = 10;
  int DistanceMethod = AUTOMATIC;
  char* GroundTruthFileName = nullptr;
  int GroundTruthSampleSize = 1000;
};

#endif
