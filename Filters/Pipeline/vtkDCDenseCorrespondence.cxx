// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCDenseCorrespondence.h"

#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCCorrespondenceExtractor.h"
#include "vtkDCMapRefiner.h"
#include "vtkDCPathCutter.h"

#include "vtkDCJobReport.h"
#include "vtkDCSchema.h"

#include "densecorr/AutomaticSlits.h"
#include "densecorr/MapPair.h"
#include "densecorr/MarkupsLandmarks.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <array>
#include <chrono>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkDCDenseCorrespondence);

struct vtkDCDenseCorrespondence::Internals
{
  vtkNew<vtkDCPathCutter> CutSource;
  vtkNew<vtkDCPathCutter> CutTarget;
  vtkNew<vtkDCABFFlattener> FlattenSource;
  vtkNew<vtkDCABFFlattener> FlattenTarget;
  vtkNew<vtkDCBoundaryTransfer> Transfer;
  vtkNew<vtkDCCageDeformer> Cage;
  vtkNew<vtkDCMapRefiner> Refiner;
  vtkNew<vtkDCCorrespondenceExtractor> Extractor;
  vtkNew<vtkCallbackCommand> Progress;
  vtkNew<vtkCallbackCommand> Warnings;
  vtkNew<vtkCallbackCommand> Silence;
  std::array<double, NUMBER_OF_STAGES> Seconds{};
  /// The stage running now.
  int Running = 0;
  /// What each cutter reads, kept while its own side is unchanged: a new
  /// target (a batch's next), or a later stage's parameter, then leaves the
  /// template's cut and flattening as they are instead of running them again.
  std::array<vtkNew<vtkPolyData>, 2> Inputs;
  std::array<vtkMTimeType, 2> InputTimes{};
  std::array<std::shared_ptr<const densecorr::LandmarkFile>, 2> CutterLandmarks;
  /// The automatic slits the source asks for (and the shrunk landmarks no
  /// slit reaches), decided for these landmarks, source input and
  /// parameters of the source's cut and flattening.
  std::vector<densecorr::AutomaticSlit> Planned;
  std::vector<std::string> Unreached;
  std::shared_ptr<const densecorr::LandmarkFile> PlannedFor;
  vtkMTimeType PlannedInputTime = 0;
  std::string PlannedParameters;
  /// Whether this update decided them: the source's cut runs again after.
  bool PlannedNow = false;
  /// Those of them both sides could be cut with last time, the warnings for
  /// those left out, and the target they were kept for.
  std::vector<densecorr::AutomaticSlit> Kept;
  std::vector<std::string> KeptLeftOut;
  std::shared_ptr<const densecorr::LandmarkFile> KeptFor;
  vtkMTimeType KeptTargetTime = 0;
  /// The slits this update cuts with, the warnings for those left out, and
  /// all the warnings that go with them.
  std::vector<densecorr::AutomaticSlit> Slits;
  std::vector<std::string> LeftOut;
  std::vector<std::string> SlitWarnings;
  /// While stages run to decide or try slits: their share of the job's
  /// progress (start, width), and their warnings held back, since the runs
  /// that count come after.
  std::optional<std::pair<double, double>> ProgressShare;
  bool HoldWarnings = false;
  std::vector<std::string> HeldWarnings;

  /// The part [from, to] of the share of `stage` in the job's progress.
  static std::pair<double, double> shareOf(densecorr::MapStage stage, double from, double to)
  {
    const double start = densecorr::mapStageStart(stage);
    const double width = densecorr::mapStageWeight(stage);
    return {start + from * width, (to - from) * width};
  }

  vtkDCPathCutter* cutter(int side) const
  {
    return side == 0 ? this->CutSource.Get() : this->CutTarget.Get();
  }

  void setInput(int side, vtkPolyData* input)
  {
    // The MTime is a global counter: another object has another time.
    if (input->GetMTime() != this->InputTimes[side])
    {
      this->Inputs[side]->ShallowCopy(input);
      this->InputTimes[side] = input->GetMTime();
    }
    this->cutter(side)->SetInputData(this->Inputs[side]);
  }

  void setLandmarks(int side, std::shared_ptr<const densecorr::LandmarkFile> landmarks)
  {
    auto& kept = this->CutterLandmarks[side];
    const auto meshSide = side == 0 ? densecorr::Side::Source : densecorr::Side::Target;
    if (!kept || !landmarks || !densecorr::sameSide(*kept, *landmarks, meshSide))
    {
      kept = std::move(landmarks);
    }
    this->cutter(side)->SetLandmarks(kept);
  }

  Internals()
  {
    this->FlattenSource->SetInputConnection(this->CutSource->GetOutputPort(0));
    this->FlattenTarget->SetInputConnection(this->CutTarget->GetOutputPort(0));
    this->Transfer->SetSourceConnection(this->FlattenSource->GetOutputPort());
    this->Transfer->SetTargetConnection(this->FlattenTarget->GetOutputPort());
    this->Cage->SetSourceConnection(this->Transfer->GetOutputPort(0));
    this->Cage->SetTargetConnection(this->Transfer->GetOutputPort(1));
    this->Refiner->SetSourceConnection(this->Cage->GetOutputPort(0));
    this->Refiner->SetTargetConnection(this->Cage->GetOutputPort(1));
  }

  /// The stage whose outputs the extractor reads.
  vtkDCPairAlgorithm* aligned(bool refine) const
  {
    return refine ? static_cast<vtkDCPairAlgorithm*>(this->Refiner)
                  : static_cast<vtkDCPairAlgorithm*>(this->Cage);
  }

  void connectExtractor(bool refine)
  {
    for (int port = 0; port < 2; ++port)
    {
      this->Extractor->SetInputConnection(port, this->aligned(refine)->GetOutputPort(port));
    }
  }

  /// Updates stage s and adds its time to the job's (a cut and a
  /// flattening may run twice: for the automatic slits, then with them).
  void run(int s)
  {
    const auto start = std::chrono::steady_clock::now();
    this->stage(s)->Update();
    this->Seconds[s] +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  vtkDCAlgorithm* stage(int s) const
  {
    const std::array<vtkDCAlgorithm*, NUMBER_OF_STAGES> stages = {this->CutSource, this->CutTarget,
      this->FlattenSource, this->FlattenTarget, this->Transfer, this->Cage, this->Refiner,
      this->Extractor};
    return stages[s];
  }
};

namespace
{
static_assert(vtkDCDenseCorrespondence::NUMBER_OF_STAGES == densecorr::mapStageCount,
  "the composite runs the steps of densecorr::mapPair");

densecorr::MapStage mapStage(int stage)
{
  return static_cast<densecorr::MapStage>(stage);
}
} // namespace

vtkDCDenseCorrespondence::vtkDCDenseCorrespondence()
  : Stages(std::make_unique<Internals>())
{
  this->SetNumberOfInputPorts(4);
  this->Stages->Progress->SetClientData(this);
  this->Stages->Progress->SetCallback(&vtkDCDenseCorrespondence::OnStageProgress);
  // The stages' warnings become this filter's, so that whoever watches it
  // hears them, named after their stage.
  this->Stages->Warnings->SetClientData(this);
  this->Stages->Warnings->SetCallback(&vtkDCDenseCorrespondence::OnStageWarning);
  for (int s = 0; s < NUMBER_OF_STAGES; ++s)
  {
    this->Stages->stage(s)->AddObserver(vtkCommand::ProgressEvent, this->Stages->Progress);
    this->Stages->stage(s)->AddObserver(vtkCommand::WarningEvent, this->Stages->Warnings);
    // Errors come back through GetLastError() and this filter's own error.
    this->Stages->stage(s)->AddObserver(vtkCommand::ErrorEvent, this->Stages->Silence);
    this->Stages->stage(s)->GetExecutive()->AddObserver(
      vtkCommand::ErrorEvent, this->Stages->Silence);
  }
}

vtkDCDenseCorrespondence::~vtkDCDenseCorrespondence()
{
  this->SetLandmarkFileName(nullptr);
}

int vtkDCDenseCorrespondence::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port < 2)
  {
    return this->Superclass::FillInputPortInformation(port, info);
  }
  return FillLandmarkPortInformation(info);
}

std::shared_ptr<const densecorr::LandmarkFile> vtkDCDenseCorrespondence::LandmarksOf(
  vtkInformationVector** inputVector)
{
  vtkDataObject* source = vtkDataObject::GetData(inputVector[2], 0);
  vtkDataObject* target = vtkDataObject::GetData(inputVector[3], 0);
  if (!source && !target)
  {
    if (!this->Landmarks && (!this->LandmarkFileName || !*this->LandmarkFileName))
    {
      throw densecorr::Error("vtkDCDenseCorrespondence: no landmarks: give LandmarkFileName, or "
                             "each mesh's landmarks on inputs 2 (source) and 3 (target)");
    }
    return this->Landmarks;
  }
  if (!source || !target)
  {
    throw densecorr::Error(std::string("vtkDCDenseCorrespondence: the ") +
      (source ? "source" : "target") + " mesh's landmarks are connected (input " +
      (source ? "2" : "3") + "), the " + (source ? "target" : "source") +
      " mesh's are not: connect both");
  }
  using densecorr::vtk::schema::readLandmarkPort;
  // One after the other: an error names the source's before the target's.
  // Paired on every update: the cutters keep what they had while their side
  // is unchanged (Internals::setLandmarks).
  const auto sourceLandmarks = readLandmarkPort(inputVector, 2, "the landmarks on input 2");
  return std::make_shared<const densecorr::LandmarkFile>(densecorr::pairMeshLandmarks(
    *sourceLandmarks, *readLandmarkPort(inputVector, 3, "the landmarks on input 3")));
}

void vtkDCDenseCorrespondence::SetLandmarks(
  std::shared_ptr<const densecorr::LandmarkFile> landmarks)
{
  if (this->Landmarks != landmarks)
  {
    this->Landmarks = std::move(landmarks);
    this->Modified();
  }
}

std::string vtkDCDenseCorrespondence::GetReport()
{
  vtkPolyData* mapped = this->GetSourceOutput();
  if (*this->GetLastError() || !mapped || mapped->GetNumberOfPoints() == 0)
  {
    return "";
  }
  return densecorr::vtk::jobReport(this).dump();
}

const char* vtkDCDenseCorrespondence::GetStageName(int stage)
{
  return stage >= 0 && stage < NUMBER_OF_STAGES ? densecorr::mapStageName(mapStage(stage)) : "";
}

double vtkDCDenseCorrespondence::GetStageSeconds(int stage) const
{
  return stage >= 0 && stage < NUMBER_OF_STAGES ? this->Stages->Seconds[stage] : 0.0;
}

vtkDCAlgorithm* vtkDCDenseCorrespondence::GetStage(int stage)
{
  return stage >= 0 && stage < NUMBER_OF_STAGES ? this->Stages->stage(stage) : nullptr;
}

vtkPolyData* vtkDCDenseCorrespondence::GetSegmentedSource()
{
  return this->Stages->CutSource->GetOutput(0);
}
vtkPolyData* vtkDCDenseCorrespondence::GetSegmentedTarget()
{
  return this->Stages->CutTarget->GetOutput(0);
}
vtkPolyData* vtkDCDenseCorrespondence::GetSourcePaths()
{
  return this->Stages->CutSource->GetOutput(1);
}
vtkPolyData* vtkDCDenseCorrespondence::GetTargetPaths()
{
  return this->Stages->CutTarget->GetOutput(1);
}
vtkPolyData* vtkDCDenseCorrespondence::GetFlatSource()
{
  return this->Stages->FlattenSource->GetOutput();
}
vtkPolyData* vtkDCDenseCorrespondence::GetFlatTarget()
{
  return this->Stages->FlattenTarget->GetOutput();
}
vtkPolyData* vtkDCDenseCorrespondence::GetAlignedSource()
{
  return this->Stages->aligned(this->Refine)->GetOutput(0);
}
vtkPolyData* vtkDCDenseCorrespondence::GetAlignedTarget()
{
  return this->Stages->aligned(this->Refine)->GetOutput(1);
}

void vtkDCDenseCorrespondence::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto landmarks = this->LandmarksOf(inputVector);
  Internals& stages = *this->Stages;
  // Every parameter reaches its stage here (the stages only re-run when one
  // of theirs, or their input, changed).
  for (int side = 0; side < 2; ++side)
  {
    stages.setInput(side, vtkPolyData::GetData(inputVector[side], 0));
    vtkDCPathCutter* cutter = stages.cutter(side);
    cutter->SetLandmarkFileName(this->LandmarkFileName);
    cutter->SetGeodesicMethod(this->GeodesicMethod);
    cutter->SetAllowNonDiskParts(this->AllowNonDiskParts);
    cutter->SetFillHoles(this->FillHoles);
    cutter->SetSnap(this->Snap);
  }
  stages.CutSource->SetSideToSource();
  stages.CutTarget->SetSideToTarget();
  for (vtkDCABFFlattener* flattener : {stages.FlattenSource.Get(), stages.FlattenTarget.Get()})
  {
    flattener->SetMaximumIterations(this->MaximumIterations);
    flattener->SetMinimumAngle(this->MinimumAngle);
    flattener->SetMaximumAngle(this->MaximumAngle);
  }
  stages.Transfer->SetReference(this->Reference);
  stages.Cage->SetMaximumSteps(this->MaximumSteps);
  stages.Refiner->SetMaximumIterations(this->RefinementMaximumIterations);
  stages.Refiner->SetRelativeDecrease(this->RefinementRelativeDecrease);
  stages.connectExtractor(this->Refine);
  stages.Extractor->SetOutsideTolerance(this->OutsideTolerance);
  stages.Seconds.fill(0.0);
  stages.PlannedNow = false;
  stages.Slits.clear();
  stages.LeftOut.clear();
  stages.SlitWarnings.clear();
  this->RunStages(this->AutomaticSlits ? this->WithAutomaticSlits(landmarks) : landmarks);
  if (this->AutomaticSlits)
  {
    stages.Kept = stages.Slits;
    stages.KeptLeftOut = stages.LeftOut;
    stages.KeptFor = stages.PlannedFor;
    stages.KeptTargetTime = stages.InputTimes[1];
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(stages.Extractor->GetOutput(0));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(stages.Extractor->GetOutput(1));
}

void vtkDCDenseCorrespondence::RunStage(int s)
{
  Internals& stages = *this->Stages;
  this->CheckAbortOrThrow();
  stages.Running = s;
  stages.stage(s)->SetAbortExecute(0);
  stages.run(s);
  if (stages.stage(s)->GetLastUpdateCancelled())
  {
    // Aborted through this filter (OnStageProgress): the stage must run
    // again next time, and nothing after it runs now.
    stages.stage(s)->Modified();
    throw densecorr::Cancelled();
  }
}

void vtkDCDenseCorrespondence::RunStages(std::shared_ptr<const densecorr::LandmarkFile> landmarks)
{
  Internals& stages = *this->Stages;
  for (int side = 0; side < 2; ++side)
  {
    stages.setLandmarks(side, landmarks);
  }
  // One stage at a time: the flattener's sparse Cholesky already keeps the
  // cores busy (OpenBLAS), and two side by side were measured slower.
  for (int s = 0; s < NUMBER_OF_STAGES; ++s)
  {
    if (s == MAP_REFINEMENT && !this->Refine)
    {
      continue;
    }
    if (s == CUT_SOURCE && stages.PlannedNow)
    {
      // The cut with the slits ends the share of the run that decided them.
      stages.ProgressShare = Internals::shareOf(densecorr::MapStage::CutSource, 0.9, 1.0);
    }
    this->RunStage(s);
    stages.ProgressShare.reset();
    if (s <= CUT_TARGET && *stages.stage(s)->GetLastError() && !stages.Slits.empty())
    {
      this->KeepSlitsThatCut();
      this->RunStages(stages.Slits.empty()
          ? stages.PlannedFor
          : std::make_shared<const densecorr::LandmarkFile>(
              densecorr::withSlits(*stages.PlannedFor, stages.Slits)));
      return;
    }
    this->RequireSuccess(s);
    if (s == CUT_TARGET)
    {
      this->WarnSlits();
    }
  }
}

void vtkDCDenseCorrespondence::WarnSlits()
{
  const Internals& stages = *this->Stages;
  const std::string stage = std::string(GetStageName(CUT_SOURCE)) + ": ";
  if (!stages.Slits.empty())
  {
    this->Warn(stage + densecorr::describeSlits(*stages.PlannedFor, stages.Slits));
  }
  for (const auto& warning : stages.SlitWarnings)
  {
    this->Warn(stage + warning);
  }
}

void vtkDCDenseCorrespondence::KeepSlitsThatCut()
{
  Internals& stages = *this->Stages;
  const auto cutBoth = [this, &stages](const densecorr::LandmarkFile& file)
  {
    const auto landmarks = std::make_shared<const densecorr::LandmarkFile>(file);
    for (int side = 0; side < 2; ++side)
    {
      const int s = side == 0 ? CUT_SOURCE : CUT_TARGET;
      stages.setLandmarks(side, landmarks);
      this->RunStage(s);
      if (*stages.stage(s)->GetLastError())
      {
        throw densecorr::Error(stages.stage(s)->GetLastError());
      }
    }
  };
  // The trials' progress stands still and their warnings are not the job's.
  stages.ProgressShare = Internals::shareOf(densecorr::MapStage::CutTarget, 0.0, 0.0);
  stages.HoldWarnings = true;
  stages.LeftOut.clear();
  try
  {
    stages.Slits =
      densecorr::slitsThatCut(*stages.PlannedFor, stages.Planned, cutBoth, stages.LeftOut);
  }
  catch (...)
  {
    stages.ProgressShare.reset();
    stages.HoldWarnings = false;
    stages.HeldWarnings.clear();
    throw;
  }
  stages.ProgressShare.reset();
  stages.HoldWarnings = false;
  stages.HeldWarnings.clear();
  stages.SlitWarnings = stages.Unreached;
  stages.SlitWarnings.insert(
    stages.SlitWarnings.end(), stages.LeftOut.begin(), stages.LeftOut.end());
}

std::shared_ptr<const densecorr::LandmarkFile> vtkDCDenseCorrespondence::WithAutomaticSlits(
  std::shared_ptr<const densecorr::LandmarkFile> landmarks)
{
  Internals& stages = *this->Stages;
  if (!landmarks)
  {
    try
    {
      landmarks = std::make_shared<const densecorr::LandmarkFile>(
        densecorr::readLandmarks(this->LandmarkFileName ? this->LandmarkFileName : ""));
    }
    catch (const densecorr::Error& error)
    {
      throw densecorr::Error(std::string(GetStageName(CUT_SOURCE)) + ": " + error.what());
    }
  }
  // Any parameter of the source's cut or flattening can change the plan.
  std::ostringstream parameters;
  parameters << std::setprecision(17) << this->GeodesicMethod << ' ' << this->AllowNonDiskParts
             << ' ' << this->FillHoles << ' ' << this->Snap << ' ' << this->MaximumIterations << ' '
             << this->MinimumAngle << ' ' << this->MaximumAngle;
  if (!stages.PlannedFor || stages.PlannedInputTime != stages.InputTimes[0] ||
    stages.PlannedParameters != parameters.str() ||
    !densecorr::sameSide(*stages.PlannedFor, *landmarks, densecorr::Side::Source))
  {
    this->PlanSlits(landmarks);
    stages.PlannedParameters = parameters.str();
  }
  stages.PlannedFor = landmarks;
  // Those kept for this target last time, if it is the same, spare the
  // trials that found them.
  const bool sameTarget = stages.KeptFor && stages.KeptTargetTime == stages.InputTimes[1] &&
    densecorr::sameSide(*stages.KeptFor, *landmarks, densecorr::Side::Target);
  stages.Slits = sameTarget ? stages.Kept : stages.Planned;
  stages.LeftOut = sameTarget ? stages.KeptLeftOut : std::vector<std::string>{};
  stages.SlitWarnings = stages.Unreached;
  stages.SlitWarnings.insert(
    stages.SlitWarnings.end(), stages.LeftOut.begin(), stages.LeftOut.end());
  return stages.Slits.empty() ? landmarks
                              : std::make_shared<const densecorr::LandmarkFile>(
                                  densecorr::withSlits(*landmarks, stages.Slits));
}

void vtkDCDenseCorrespondence::PlanSlits(std::shared_ptr<const densecorr::LandmarkFile> landmarks)
{
  Internals& stages = *this->Stages;
  stages.setLandmarks(0, landmarks);
  // Held back until it is known whether these runs are the ones that count
  // (no slit: nothing runs again) or not.
  stages.HoldWarnings = true;
  stages.HeldWarnings.clear();
  const std::array<std::pair<int, std::pair<double, double>>, 2> runs{
    {{CUT_SOURCE, Internals::shareOf(densecorr::MapStage::CutSource, 0.0, 0.2)},
      {FLATTEN_SOURCE, Internals::shareOf(densecorr::MapStage::CutSource, 0.2, 0.9)}}};
  for (const auto& [s, share] : runs)
  {
    stages.ProgressShare = share;
    this->RunStage(s);
    stages.ProgressShare.reset();
    if (*stages.stage(s)->GetLastError())
    {
      stages.HoldWarnings = false;
      this->RequireSuccess(s);
    }
  }
  stages.HoldWarnings = false;
  stages.Unreached.clear();
  stages.Planned =
    densecorr::automaticSlits(densecorr::vtk::schema::readSegmentedMesh(
                                stages.FlattenSource->GetOutput(), "the flattened source", true),
      *landmarks, {}, &stages.Unreached);
  if (stages.Planned.empty())
  {
    for (const auto& warning : stages.HeldWarnings)
    {
      this->Warn(warning);
    }
  }
  stages.HeldWarnings.clear();
  stages.PlannedInputTime = stages.InputTimes[0];
  stages.PlannedNow = !stages.Planned.empty();
  stages.KeptFor.reset();
}

std::vector<std::vector<std::string>> vtkDCDenseCorrespondence::GetAutomaticOpenPaths() const
{
  std::vector<std::vector<std::string>> paths;
  for (const auto& slit : this->Stages->Slits)
  {
    paths.emplace_back();
    for (const int landmark : slit.path)
    {
      paths.back().push_back(this->Stages->PlannedFor->landmarks[landmark].name);
    }
  }
  return paths;
}

int vtkDCDenseCorrespondence::StageOf(vtkObject* caller) const
{
  int stage = 0;
  while (stage + 1 < NUMBER_OF_STAGES && this->Stages->stage(stage) != caller)
  {
    ++stage;
  }
  return stage;
}

void vtkDCDenseCorrespondence::OnStageProgress(
  vtkObject* caller, unsigned long, void* self, void* data)
{
  auto* job = static_cast<vtkDCDenseCorrespondence*>(self);
  const int s = job->Stages->Running;
  if (job->StageOf(caller) != s)
  {
    return;
  }
  const auto& share = job->Stages->ProgressShare;
  job->UpdateProgress(share ? share->first + share->second * *static_cast<double*>(data)
                            : densecorr::mapStageStart(mapStage(s)) +
        densecorr::mapStageWeight(mapStage(s)) * *static_cast<double*>(data));
  // An abort of this filter (during the update just now, or before) aborts
  // the stage that runs now: it sees it at its next progress report.
  if (job->GetAbortExecute())
  {
    job->Stages->stage(s)->AbortExecuteOn();
  }
}

void vtkDCDenseCorrespondence::OnStageWarning(
  vtkObject* caller, unsigned long, void* self, void* data)
{
  auto* job = static_cast<vtkDCDenseCorrespondence*>(self);
  const std::string text = std::string(GetStageName(job->StageOf(caller))) + ": " +
    (data ? static_cast<const char*>(data) : "");
  if (job->Stages->HoldWarnings)
  {
    job->Stages->HeldWarnings.push_back(text);
    return;
  }
  job->Warn(text);
}

void vtkDCDenseCorrespondence::RequireSuccess(int stage)
{
  const char* error = this->Stages->stage(stage)->GetLastError();
  if (*error)
  {
    throw densecorr::Error(std::string(GetStageName(stage)) + ": " + error);
  }
}

void vtkDCDenseCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "LandmarkFileName: " << (this->LandmarkFileName ? this->LandmarkFileName : "(none)")
     << "\n";
  os << indent << "GeodesicMethod: "
     << (this->GeodesicMethod == vtkDCPathCutter::SMOOTH ? "smooth" : "edge Dijkstra") << "\n";
  os << indent << "AllowNonDiskParts: " << (this->AllowNonDiskParts ? "on" : "off") << "\n";
  os << indent << "AutomaticSlits: " << (this->AutomaticSlits ? "on" : "off") << "\n";
  os << indent << "FillHoles: " << (this->FillHoles ? "on" : "off") << "\n";
  os << indent << "Snap: " << this->Snap << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  static const char* const references[] = {"lower distortion", "source", "target"};
  os << indent << "Reference: " << references[this->Reference] << "\n";
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
  os << indent << "Refine: " << (this->Refine ? "on" : "off") << "\n";
  os << indent << "RefinementMaximumIterations: " << this->RefinementMaximumIterations << "\n";
  os << indent << "RefinementRelativeDecrease: " << this->RefinementRelativeDecrease << "\n";
  os << indent << "OutsideTolerance: ";
  if (this->OutsideTolerance == VTK_DOUBLE_MAX)
  {
    os << "off (VTK_DOUBLE_MAX)\n";
  }
  else
  {
    os << this->OutsideTolerance << "\n";
  }
}
