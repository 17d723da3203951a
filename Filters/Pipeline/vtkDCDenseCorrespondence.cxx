// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCDenseCorrespondence.h"

#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCCorrespondenceExtractor.h"
#include "vtkDCPathCutter.h"

#include "densecorr/Mesh.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <array>
#include <chrono>
#include <string>

vtkStandardNewMacro(vtkDCDenseCorrespondence);

struct vtkDCDenseCorrespondence::Internals
{
  vtkNew<vtkDCPathCutter> CutSource;
  vtkNew<vtkDCPathCutter> CutTarget;
  vtkNew<vtkDCABFFlattener> FlattenSource;
  vtkNew<vtkDCABFFlattener> FlattenTarget;
  vtkNew<vtkDCBoundaryTransfer> Transfer;
  vtkNew<vtkDCCageDeformer> Cage;
  vtkNew<vtkDCCorrespondenceExtractor> Extractor;
  vtkNew<vtkCallbackCommand> Progress;
  vtkNew<vtkCallbackCommand> Warnings;
  vtkNew<vtkCallbackCommand> Silence;
  std::array<double, NUMBER_OF_STAGES> Seconds{};
  int Running = 0;

  Internals()
  {
    this->FlattenSource->SetInputConnection(this->CutSource->GetOutputPort(0));
    this->FlattenTarget->SetInputConnection(this->CutTarget->GetOutputPort(0));
    this->Transfer->SetSourceConnection(this->FlattenSource->GetOutputPort());
    this->Transfer->SetTargetConnection(this->FlattenTarget->GetOutputPort());
    this->Cage->SetSourceConnection(this->Transfer->GetOutputPort(0));
    this->Cage->SetTargetConnection(this->Transfer->GetOutputPort(1));
    this->Extractor->SetInputConnection(0, this->Cage->GetOutputPort(0));
    this->Extractor->SetInputConnection(1, this->Cage->GetOutputPort(1));
  }

  vtkDCAlgorithm* stage(int s) const
  {
    const std::array<vtkDCAlgorithm*, NUMBER_OF_STAGES> stages = {this->CutSource, this->CutTarget,
      this->FlattenSource, this->FlattenTarget, this->Transfer, this->Cage, this->Extractor};
    return stages[s];
  }
};

namespace
{
/// The share of the whole job each stage takes, roughly, for the progress bar.
constexpr std::array<double, vtkDCDenseCorrespondence::NUMBER_OF_STAGES> stageWeight = {
  0.08, 0.08, 0.3, 0.3, 0.08, 0.08, 0.08};

double progressBefore(int stage)
{
  double sum = 0.0;
  for (int s = 0; s < stage; ++s)
  {
    sum += stageWeight[s];
  }
  return sum;
}
} // namespace

vtkDCDenseCorrespondence::vtkDCDenseCorrespondence()
  : Stages(std::make_unique<Internals>())
{
  this->Stages->Progress->SetClientData(this);
  this->Stages->Progress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkDCDenseCorrespondence*>(clientData);
      const int s = self->Stages->Running;
      self->UpdateProgress(progressBefore(s) + stageWeight[s] * *static_cast<double*>(callData));
    });
  // The stages' warnings become this filter's, so that whoever watches it
  // hears them, named after their stage.
  this->Stages->Warnings->SetClientData(this);
  this->Stages->Warnings->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkDCDenseCorrespondence*>(clientData);
      std::string text = callData ? static_cast<const char*>(callData) : "";
      const auto start = text.find("): ");
      text = start == std::string::npos ? text : text.substr(start + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      vtkWarningWithObjectMacro(self, << GetStageName(self->Stages->Running) << ": " << text);
    });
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

const char* vtkDCDenseCorrespondence::GetStageName(int stage)
{
  static const char* const names[NUMBER_OF_STAGES] = {"cut source", "cut target", "flatten source",
    "flatten target", "boundary transfer", "cage deformation", "correspondence extraction"};
  return stage >= 0 && stage < NUMBER_OF_STAGES ? names[stage] : "";
}

double vtkDCDenseCorrespondence::GetStageSeconds(int stage) const
{
  return stage >= 0 && stage < NUMBER_OF_STAGES ? this->Stages->Seconds[stage] : 0.0;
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
  return this->Stages->Cage->GetOutput(0);
}
vtkPolyData* vtkDCDenseCorrespondence::GetAlignedTarget()
{
  return this->Stages->Cage->GetOutput(1);
}

void vtkDCDenseCorrespondence::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->LandmarkFileName || !*this->LandmarkFileName)
  {
    throw densecorr::Error("vtkDCDenseCorrespondence: no LandmarkFileName given");
  }
  Internals& stages = *this->Stages;
  vtkNew<vtkPolyData> source;
  source->ShallowCopy(vtkPolyData::GetData(inputVector[0], 0));
  vtkNew<vtkPolyData> target;
  target->ShallowCopy(vtkPolyData::GetData(inputVector[1], 0));
  stages.CutSource->SetInputData(source);
  stages.CutTarget->SetInputData(target);
  for (vtkDCPathCutter* cutter : {stages.CutSource.Get(), stages.CutTarget.Get()})
  {
    cutter->SetLandmarkFileName(this->LandmarkFileName);
    cutter->SetGeodesicMethod(this->GeodesicMethod);
  }
  stages.CutSource->SetSideToSource();
  stages.CutTarget->SetSideToTarget();
  stages.FlattenSource->SetMaxIterations(this->MaxIterations);
  stages.FlattenTarget->SetMaxIterations(this->MaxIterations);
  stages.Seconds.fill(0.0);
  for (int s = 0; s < NUMBER_OF_STAGES; ++s)
  {
    stages.Running = s;
    const auto start = std::chrono::steady_clock::now();
    vtkDCAlgorithm* stage = stages.stage(s);
    stage->Update();
    stages.Seconds[s] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (*stage->GetLastError())
    {
      throw densecorr::Error(std::string(GetStageName(s)) + ": " + stage->GetLastError());
    }
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(stages.Extractor->GetOutput(0));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(stages.Extractor->GetOutput(1));
}

void vtkDCDenseCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "LandmarkFileName: " << (this->LandmarkFileName ? this->LandmarkFileName : "(none)")
     << "\n";
  os << indent << "GeodesicMethod: " << (this->GeodesicMethod ? "smooth" : "edge Dijkstra") << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
}
