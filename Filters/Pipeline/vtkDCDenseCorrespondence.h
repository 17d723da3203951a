// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCDenseCorrespondence
 * @brief   the whole densecorr job: from two meshes and landmarks to the map
 *
 * Runs stages 1-5 on the source (input 0) and the target (input 1) with the
 * landmarks and closed paths of LandmarkFileName, or of each mesh's
 * landmarks as data on inputs 2 (source) and 3 (target: vtkDCLandmarkReader
 * or vtkDCPickedLandmarks outputs, paired by name as per-mesh landmark
 * files are, FORMATS.md): vtkDCPathCutter on each
 * side, vtkDCABFFlattener on each side, vtkDCBoundaryTransfer,
 * vtkDCCageDeformer, vtkDCMapRefiner (when Refine is on) and
 * vtkDCCorrespondenceExtractor. Output 0 is the source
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
#include "vtkDCBoundaryTransfer.h" // for ReferenceType
#include "vtkDCPairAlgorithm.h"
#include "vtkDCPathCutter.h" // for GeodesicMethodType

#include <memory>
#include <string>
#include <vector>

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

  /// The report of the last update as JSON text (FORMATS.md, "report.json",
  /// less the mesh and landmark files and the total time, which only the
  /// caller knows); "" before a successful update.
  std::string GetReport();

  ///@{
  /// Each mesh's landmarks as data (inputs 2 and 3), in place of
  /// LandmarkFileName; connect both or neither.
  void SetSourceLandmarksConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetTargetLandmarksConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(3, output);
  }
  void SetSourceLandmarksData(vtkDataObject* landmarks) { this->SetInputData(2, landmarks); }
  void SetTargetLandmarksData(vtkDataObject* landmarks) { this->SetInputData(3, landmarks); }
  ///@}

#ifndef __VTK_WRAP__
  /// The landmarks as data instead of a file (vtkDCPathCutter::SetLandmarks),
  /// for both cutters; inputs 2 and 3 come first.
  void SetLandmarks(std::shared_ptr<const densecorr::LandmarkFile> landmarks);
#endif

  // Every parameter of the stages, with the stage's name, type, default and
  // range, forwarded to both sides where a stage runs twice. The path
  // cutter's Side is not among them: the job sets it per side.

  ///@{
  /// Cut (vtkDCPathCutter): how landmarks are joined, SMOOTH geodesics that
  /// cross triangles (the default) or EDGE_DIJKSTRA shortest paths along edges.
  vtkSetClampMacro(GeodesicMethod, int, vtkDCPathCutter::EDGE_DIJKSTRA, vtkDCPathCutter::SMOOTH);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToSmooth()
  {
    this->SetGeodesicMethod(vtkDCPathCutter::SMOOTH);
  }
  void SetGeodesicMethodToEdgeDijkstra()
  {
    this->SetGeodesicMethod(vtkDCPathCutter::EDGE_DIJKSTRA);
  }
  ///@}

  ///@{
  /// Cut: keep parts that are not topological disks, with a warning, instead
  /// of failing (default off).
  vtkSetMacro(AllowNonDiskParts, bool);
  vtkGetMacro(AllowNonDiskParts, bool);
  vtkBooleanMacro(AllowNonDiskParts, bool);
  ///@}

  ///@{
  /// Cut: add open paths (slits) to the interior landmarks that the source's
  /// flattening shrinks to nothing, the tips of legs, tails, horns and
  /// fingers, so that their protrusions flatten as strips instead of
  /// folding (densecorr::automaticSlits; default on). Decided on the source
  /// and applied to both sides; GetAutomaticOpenPaths() lists them.
  vtkSetMacro(AutomaticSlits, bool);
  vtkGetMacro(AutomaticSlits, bool);
  vtkBooleanMacro(AutomaticSlits, bool);
  ///@}

#ifndef __VTK_WRAP__
  /// The open paths the last update added (AutomaticSlits), each as its
  /// landmark names from the start to the tip, as a landmark file's
  /// open_paths lists them.
  std::vector<std::vector<std::string>> GetAutomaticOpenPaths() const;
#endif

  ///@{
  /// Cut: close the meshes' holes before cutting (default on).
  vtkSetMacro(FillHoles, bool);
  vtkGetMacro(FillHoles, bool);
  vtkBooleanMacro(FillHoles, bool);
  ///@}

  ///@{
  /// Cut: barycentric distance below which a landmark reuses a vertex or lies
  /// on an edge instead of splitting a triangle (default 1e-3).
  vtkSetClampMacro(Snap, double, 0.0, 0.3);
  vtkGetMacro(Snap, double);
  ///@}

  ///@{
  /// Flatten (vtkDCABFFlattener): Newton iterations of ABF++ at most
  /// (default 20); with 0 no part converges, and each is the reconstruction
  /// of its initial angles or LSCM's flattening, whichever stretches less.
  vtkSetClampMacro(MaximumIterations, int, 0, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Flatten: smallest and largest optimal angle ABF++ aims at, in degrees
  /// (defaults 1 and 179).
  vtkSetClampMacro(MinimumAngle, double, 0.0, 60.0);
  vtkGetMacro(MinimumAngle, double);
  vtkSetClampMacro(MaximumAngle, double, 60.0, 180.0);
  vtkGetMacro(MaximumAngle, double);
  ///@}

  ///@{
  /// Align (vtkDCBoundaryTransfer): which flattening of each pair of parts
  /// gives the boundary, the LOWER_DISTORTION one (the default), or always
  /// the SOURCE's or the TARGET's.
  vtkSetClampMacro(
    Reference, int, vtkDCBoundaryTransfer::LOWER_DISTORTION, vtkDCBoundaryTransfer::TARGET);
  vtkGetMacro(Reference, int);
  void SetReferenceToLowerDistortion()
  {
    this->SetReference(vtkDCBoundaryTransfer::LOWER_DISTORTION);
  }
  void SetReferenceToSource()
  {
    this->SetReference(vtkDCBoundaryTransfer::SOURCE);
  }
  void SetReferenceToTarget()
  {
    this->SetReference(vtkDCBoundaryTransfer::TARGET);
  }
  ///@}

  ///@{
  /// Align (vtkDCCageDeformer): most steps the landmarks of one part may take
  /// (default 2000).
  vtkSetClampMacro(MaximumSteps, int, 1, 1000000);
  vtkGetMacro(MaximumSteps, int);
  ///@}

  ///@{
  /// Refine (vtkDCMapRefiner): lower each part's isometric distortion after
  /// the cage (default off: on the suite it raises the ground-truth error of
  /// more pairs than it lowers; docs/METHOD.md, stage 4b).
  vtkSetMacro(Refine, bool);
  vtkGetMacro(Refine, bool);
  vtkBooleanMacro(Refine, bool);
  ///@}

  ///@{
  /// Refine: most Newton steps per part (default 20), and the fraction of
  /// the energy above an isometry's that a step must remove to go on
  /// (default 0.01).
  vtkSetClampMacro(RefinementMaximumIterations, int, 1, 1000);
  vtkGetMacro(RefinementMaximumIterations, int);
  vtkSetClampMacro(RefinementRelativeDecrease, double, 0.0, 1.0);
  vtkGetMacro(RefinementRelativeDecrease, double);
  ///@}

  ///@{
  /// Correspondence (vtkDCCorrespondenceExtractor): how far outside its
  /// partner part an interior point may fall, relative to the part's planar
  /// bounding-box diagonal, before the update fails. The default here is
  /// VTK_DOUBLE_MAX, the check off, unlike the extractor's 0.01: the stages
  /// before it align every part, so a point outside its partner can only come
  /// from a fold they reported, and its closest triangle is then the best
  /// image there is, not a reason to lose the whole map. Set it to make such
  /// folds fail the job instead.
  vtkSetClampMacro(OutsideTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OutsideTolerance, double);
  ///@}

  /// The steps the job runs and times, in order (densecorr::MapStage's):
  /// stages 1 and 2 of docs/ARCHITECTURE.md once per side, then stages 3, 4,
  /// 4b (0 seconds when Refine is off) and 5. These are slots for GetStageSeconds() and GetStage(),
  /// not the stage numbers.
  enum Stage
  {
    CUT_SOURCE = 0,
    CUT_TARGET,
    FLATTEN_SOURCE,
    FLATTEN_TARGET,
    BOUNDARY_TRANSFER,
    CAGE_DEFORMATION,
    MAP_REFINEMENT,
    EXTRACTION,
    NUMBER_OF_STAGES
  };
  /// The name of a stage, e.g. "cut source".
  static const char* GetStageName(int stage);
  /// Wall time of a stage in the last update, in seconds.
  double GetStageSeconds(int stage) const;
  /// The filter that runs a stage (nullptr for no stage), to look at: the
  /// parameters set here reach it at the next update. Changing it directly
  /// is overridden then.
  vtkDCAlgorithm* GetStage(int stage);

  ///@{
  /// Intermediate results of the last update (empty before one): the
  /// segmented meshes, the flattenings, the aligned flattenings (the
  /// refiner's output when Refine is on, else the cage deformer's).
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

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
#ifndef __VTK_WRAP__
  /// The landmarks of inputs 2 and 3 paired, else those of SetLandmarks(),
  /// else none (the cutters read LandmarkFileName).
  std::shared_ptr<const densecorr::LandmarkFile> LandmarksOf(vtkInformationVector** inputVector);
  /// `landmarks` (nullptr: LandmarkFileName's) with the automatic slits
  /// that the source, cut and flattened with them, asks for; the source's
  /// stages run for it unless its input and landmarks are as last time.
  std::shared_ptr<const densecorr::LandmarkFile> WithAutomaticSlits(
    std::shared_ptr<const densecorr::LandmarkFile> landmarks);
  /// Runs stage s; throws densecorr::Cancelled when it was aborted.
  void RunStage(int s);
  /// Cuts and flattens the source with `landmarks` and decides the slits
  /// it asks for (densecorr::automaticSlits).
  void PlanSlits(std::shared_ptr<const densecorr::LandmarkFile> landmarks);
  /// Keeps, of the planned slits, those that both sides can be cut with
  /// (densecorr::slitsThatCut), running both cuts for each.
  void KeepSlitsThatCut();
  /// The warnings that name the slits added and those left out.
  void WarnSlits();
  /// Runs every stage in order, cut with `landmarks`; where a cut fails with
  /// automatic slits, again without them.
  void RunStages(std::shared_ptr<const densecorr::LandmarkFile> landmarks);
#endif
  /// Throws the stage's error, named after it, if its last update failed.
  void RequireSuccess(int stage);
  int StageOf(vtkObject* caller) const;
  static void OnStageProgress(vtkObject* caller, unsigned long event, void* self, void* data);
  static void OnStageWarning(vtkObject* caller, unsigned long event, void* self, void* data);
  struct Internals;
  std::unique_ptr<Internals> Stages;
  char* LandmarkFileName = nullptr;
#ifndef __VTK_WRAP__
  std::shared_ptr<const densecorr::LandmarkFile> Landmarks;
#endif
  int GeodesicMethod = vtkDCPathCutter::SMOOTH;
  bool AllowNonDiskParts = false;
  bool AutomaticSlits = true;
  bool FillHoles = true;
  double Snap = 1e-3;
  int MaximumIterations = 20;
  double MinimumAngle = 1.0;
  double MaximumAngle = 179.0;
  int Reference = vtkDCBoundaryTransfer::LOWER_DISTORTION;
  int MaximumSteps = 2000;
  bool Refine = false;
  int RefinementMaximumIterations = 20;
  double RefinementRelativeDecrease = 0.01;
  double OutsideTolerance = VTK_DOUBLE_MAX;
};

#endif
