// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCDenseCorrespondence
 * @brief   the whole densecorr job: from two meshes and landmarks to the map
 *
 * Runs stages 1-5 on the source (input 0) and the target (input 1) with the
 * landmarks and closed paths of LandmarkFileName: vtkDCPathCutter on each
 * side, vtkDCABFFlattener on each side, vtkDCBoundaryTransfer,
 * vtkDCCageDeformer and vtkDCCorrespondenceExtractor. Output 0 is the source
 * mapped to the target and output 1 the target mapped to the source, exactly
 * as FORMATS.md describes `source_to_target.vtp` and `target_to_source.vtp`.
 * Progress runs across the stages; GetStageSeconds() tells where the time
 * went, and the intermediate results stay available for inspection. Folds
 * that the alignment cannot avoid are reported as warnings and in the
 * stages' field data, and do not stop the job: a point that one leaves
 * outside its partner part maps to the closest triangle.
 */
#ifndef vtkDCDenseCorrespondence_h
#define vtkDCDenseCorrespondence_h

#include "DenseCorrPipelineModule.h"
#include "vtkDCPairAlgorithm.h"

#include <memory>

class DENSECORRPIPELINE_EXPORT vtkDCDenseCorrespondence : public vtkDCPairAlgorithm
{
public:
  static vtkDCDenseCorrespondence* New();
  vtkTypeMacro(vtkDCDenseCorrespondence, vtkDCPairAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The `*.landmarks.json` file of the pair.
  vtkSetStringMacro(LandmarkFileName);
  vtkGetStringMacro(LandmarkFileName);
  ///@}

  ///@{
  /// Smooth geodesics (1, the default) or edge Dijkstra paths (0) for the cuts.
  vtkSetClampMacro(GeodesicMethod, int, 0, 1);
  vtkGetMacro(GeodesicMethod, int);
  ///@}

  ///@{
  /// Newton iterations of ABF++ at most (default 20).
  vtkSetClampMacro(MaxIterations, int, 0, 1000);
  vtkGetMacro(MaxIterations, int);
  ///@}

  /// The stages, in order: 0 cut source, 1 cut target, 2 flatten source,
  /// 3 flatten target, 4 boundary transfer, 5 cage deformation, 6 extraction.
  enum Stage
  {
    CUT_SOURCE = 0,
    CUT_TARGET,
    FLATTEN_SOURCE,
    FLATTEN_TARGET,
    BOUNDARY_TRANSFER,
    CAGE_DEFORMATION,
    EXTRACTION,
    NUMBER_OF_STAGES
  };
  /// The name of a stage, e.g. "cut source".
  static const char* GetStageName(int stage);
  /// Wall time of a stage in the last update, in seconds.
  double GetStageSeconds(int stage) const;

  ///@{
  /// Intermediate results of the last update (empty before one): the
  /// segmented meshes, the flattenings, the aligned flattenings.
  vtkPolyData* GetSegmentedSource();
  vtkPolyData* GetSegmentedTarget();
  vtkPolyData* GetSourcePaths();
  vtkPolyData* GetTargetPaths();
  vtkPolyData* GetFlatSource();
  vtkPolyData* GetFlatTarget();
  vtkPolyData* GetAlignedSource();
  vtkPolyData* GetAlignedTarget();
  ///@}

  vtkDCDenseCorrespondence(const vtkDCDenseCorrespondence&) = delete;
  void operator=(const vtkDCDenseCorrespondence&) = delete;

protected:
  vtkDCDenseCorrespondence();
  ~vtkDCDenseCorrespondence() override;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  /// Throws the stage's error, named after it, if its last update failed.
  void RequireSuccess(int stage);
  int StageOf(vtkObject* caller) const;
  static void OnStageProgress(vtkObject* caller, unsigned long event, void* self, void* data);
  static void OnStageWarning(vtkObject* caller, unsigned long event, void* self, void* data);
  struct Internals;
  std::unique_ptr<Internals> Stages;
  char* LandmarkFileName = nullptr;
  int GeodesicMethod = 1;
  int MaxIterations = 20;
};

#endif
