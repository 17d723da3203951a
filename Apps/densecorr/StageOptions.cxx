// SPDX-License-Identifier: GPL-3.0-or-later
#include "StageOptions.h"

#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCDenseCorrespondence.h"
#include "vtkDCMapRefiner.h"
#include "vtkDCPathCutter.h"

#include <vtkNew.h>
#include <vtkType.h>

namespace densecorr::app
{

const std::set<std::string> CutOptions::options = {"geodesic-method", "snap"};
const std::set<std::string> CutOptions::flags = {
  "allow-non-disk-parts", "fill-holes", "no-fill-holes"};
const std::set<std::string> CutOptions::jobFlags = {"automatic-slits", "no-automatic-slits"};
// The defaults and ranges are the filters' own, read off a new one.
CutOptions::CutOptions(const CommandLine& line)
{
  vtkNew<vtkDCPathCutter> defaults;
  const bool smooth = defaults->GetGeodesicMethod() == vtkDCPathCutter::SMOOTH;
  this->geodesicMethod = line.choice("geodesic-method", {"smooth", "edge-dijkstra"},
                           smooth ? "smooth" : "edge-dijkstra") == "smooth"
    ? vtkDCPathCutter::SMOOTH
    : vtkDCPathCutter::EDGE_DIJKSTRA;
  this->allowNonDiskParts = line.has("allow-non-disk-parts");
  this->fillHoles = line.toggle("fill-holes", defaults->GetFillHoles());
  this->automaticSlits =
    line.toggle("automatic-slits", vtkNew<vtkDCDenseCorrespondence>()->GetAutomaticSlits());
  this->snap = line.real(
    "snap", defaults->GetSnap(), defaults->GetSnapMinValue(), defaults->GetSnapMaxValue());
}

void CutOptions::applyTo(vtkDCPathCutter* cutter) const
{
  cutter->SetGeodesicMethod(this->geodesicMethod);
  cutter->SetAllowNonDiskParts(this->allowNonDiskParts);
  cutter->SetFillHoles(this->fillHoles);
  cutter->SetSnap(this->snap);
}

const std::set<std::string> FlattenOptions::options = {
  "maximum-iterations", "minimum-angle", "maximum-angle"};
FlattenOptions::FlattenOptions(const CommandLine& line)
{
  vtkNew<vtkDCABFFlattener> defaults;
  this->maximumIterations = line.integer("maximum-iterations", defaults->GetMaximumIterations(),
    defaults->GetMaximumIterationsMinValue(), defaults->GetMaximumIterationsMaxValue());
  this->minimumAngle = line.real("minimum-angle", defaults->GetMinimumAngle(),
    defaults->GetMinimumAngleMinValue(), defaults->GetMinimumAngleMaxValue());
  this->maximumAngle = line.real("maximum-angle", defaults->GetMaximumAngle(),
    defaults->GetMaximumAngleMinValue(), defaults->GetMaximumAngleMaxValue());
}

void FlattenOptions::applyTo(vtkDCABFFlattener* flattener) const
{
  flattener->SetMaximumIterations(this->maximumIterations);
  flattener->SetMinimumAngle(this->minimumAngle);
  flattener->SetMaximumAngle(this->maximumAngle);
}

const std::set<std::string> AlignOptions::options = {"reference", "maximum-steps",
  "refinement-maximum-iterations", "refinement-relative-decrease", "outside-tolerance"};
const std::set<std::string> AlignOptions::flags = {"refine", "no-refine"};
AlignOptions::AlignOptions(const CommandLine& line)
  : outsideTolerance(VTK_DOUBLE_MAX)
{
  vtkNew<vtkDCCageDeformer> defaults;
  this->maximumSteps = line.integer("maximum-steps", defaults->GetMaximumSteps(),
    defaults->GetMaximumStepsMinValue(), defaults->GetMaximumStepsMaxValue());
  vtkNew<vtkDCDenseCorrespondence> job;
  this->refine = line.toggle("refine", job->GetRefine());
  vtkNew<vtkDCMapRefiner> refiner;
  this->refinementMaximumIterations =
    line.integer("refinement-maximum-iterations", refiner->GetMaximumIterations(),
      refiner->GetMaximumIterationsMinValue(), refiner->GetMaximumIterationsMaxValue());
  this->refinementRelativeDecrease =
    line.real("refinement-relative-decrease", refiner->GetRelativeDecrease(),
      refiner->GetRelativeDecreaseMinValue(), refiner->GetRelativeDecreaseMaxValue());
  const std::string reference =
    line.choice("reference", {"lower-distortion", "source", "target"}, "lower-distortion");
  this->reference = reference == "source" ? vtkDCBoundaryTransfer::SOURCE
    : reference == "target"               ? vtkDCBoundaryTransfer::TARGET
                                          : vtkDCBoundaryTransfer::LOWER_DISTORTION;
  const std::string tolerance = line.value("outside-tolerance", "off");
  if (tolerance != "off")
  {
    try
    {
      this->outsideTolerance = line.real("outside-tolerance", 0.0, 0.0, VTK_DOUBLE_MAX);
    }
    catch (const UsageError&)
    {
      throw UsageError{
        "--outside-tolerance must be off or a number of at least 0, not '" + tolerance + "'"};
    }
  }
}

std::set<std::string> join(std::initializer_list<std::set<std::string>> sets)
{
  std::set<std::string> all;
  for (const auto& set : sets)
  {
    all.insert(set.begin(), set.end());
  }
  return all;
}

} // namespace densecorr::app
