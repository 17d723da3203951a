// SPDX-License-Identifier: GPL-3.0-or-later
#include "StageOptions.h"

#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCPathCutter.h"

#include <vtkType.h>

namespace densecorr::app
{

const std::set<std::string> CutOptions::options = {"geodesic-method", "snap"};
const std::set<std::string> CutOptions::flags = {
  "allow-non-disk-parts", "fill-holes", "no-fill-holes"};
CutOptions::CutOptions(const CommandLine& line)
  : geodesicMethod(line.choice("geodesic-method", {"smooth", "edge-dijkstra"}, "smooth") == "smooth"
        ? vtkDCPathCutter::SMOOTH
        : vtkDCPathCutter::EDGE_DIJKSTRA)
  , allowNonDiskParts(line.has("allow-non-disk-parts"))
  , fillHoles(line.toggle("fill-holes", true))
  , snap(line.real("snap", 1e-3, 0.0, 0.3))
{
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
  : maximumIterations(line.integer("maximum-iterations", 20, 0, 1000))
  , minimumAngle(line.real("minimum-angle", 1.0, 0.0, 60.0))
  , maximumAngle(line.real("maximum-angle", 179.0, 60.0, 180.0))
{
}

void FlattenOptions::applyTo(vtkDCABFFlattener* flattener) const
{
  flattener->SetMaximumIterations(this->maximumIterations);
  flattener->SetMinimumAngle(this->minimumAngle);
  flattener->SetMaximumAngle(this->maximumAngle);
}

const std::set<std::string> AlignOptions::options = {
  "reference", "maximum-steps", "outside-tolerance"};
AlignOptions::AlignOptions(const CommandLine& line)
  : maximumSteps(line.integer("maximum-steps", 2000, 1, 1000000))
  , outsideTolerance(VTK_DOUBLE_MAX)
{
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
