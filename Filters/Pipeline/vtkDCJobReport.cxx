// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCJobReport.h"

#include "vtkDCDenseCorrespondence.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/BoundaryTransfer.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace densecorr::vtk
{

namespace
{
using json = nlohmann::json;

/// The per-part field arrays of `mesh` named here, as JSON values for part p.
json partFigures(
  vtkPolyData* mesh, int p, const std::vector<std::pair<const char*, const char*>>& names)
{
  json figures = json::object();
  vtkFieldData* field = mesh->GetFieldData();
  for (const auto& [array, key] : names)
  {
    if (auto* strings = vtkStringArray::SafeDownCast(field->GetAbstractArray(array)))
    {
      figures[key] = strings->GetValue(p);
    }
    else if (vtkDataArray* numbers = field->GetArray(array))
    {
      const double value = numbers->GetComponent(p, 0);
      if (numbers->GetDataType() != VTK_DOUBLE && numbers->GetDataType() != VTK_FLOAT)
      {
        figures[key] = static_cast<long long>(value);
      }
      else
      {
        figures[key] = value;
      }
    }
  }
  return figures;
}

int flippedTriangles(vtkPolyData* planar)
{
  return countFlipped(toTriangleMesh(planar, "aligned mesh").triangles, planarPoints(planar));
}

/// The map refinement's distortion figures of tuple p of the arrays named
/// `prefix` + figure + `suffix` (vtkDCSchema.h), keyed in snake case.
json distortionReport(vtkFieldData* field, const std::string& prefix, const char* suffix, int p)
{
  static const char* const keys[] = {"energy", "area_distortion_mean", "area_distortion_p90",
    "conformal_distortion_mean", "conformal_distortion_p90"};
  json figures = json::object();
  int k = 0;
  for (const auto& figure : schema::distortionFigures)
  {
    figures[keys[k++]] =
      field->GetArray((prefix + figure.name + suffix).c_str())->GetComponent(p, 0);
  }
  return figures;
}

/// Before and after the refinement: of part p, or of the whole mesh (p < 0).
json refinementReport(vtkPolyData* refined, int p)
{
  vtkFieldData* field = refined->GetFieldData();
  const std::string prefix = p < 0 ? "" : schema::PartPrefix;
  json figures = p < 0
    ? json::object()
    : partFigures(refined, p,
        {{schema::PartRefined, "refined"}, {schema::PartRefinementIterations, "iterations"},
          {schema::PartRefinementSeconds, "seconds"}});
  figures["before"] = distortionReport(field, prefix, schema::BeforeSuffix, std::max(p, 0));
  figures["after"] = distortionReport(field, prefix, schema::AfterSuffix, std::max(p, 0));
  return figures;
}

json partsReport(vtkDCDenseCorrespondence* job)
{
  vtkPolyData* segmented = job->GetSegmentedSource();
  const auto landmarks = schema::readPartLandmarks(segmented->GetFieldData());
  vtkPolyData* aligned = job->GetAlignedSource();
  vtkPolyData* alignedTarget = job->GetAlignedTarget();
  const std::vector<std::pair<const char*, const char*>> flattening = {
    {schema::PartMethod, "method"}, {schema::PartIterations, "iterations"},
    {schema::PartConverged, "converged"}, {schema::PartStretchL2, "stretch_l2"},
    {schema::PartStretchLinf, "stretch_linf"}, {schema::PartAngleErrorMean, "angle_error_mean"},
    {schema::PartAngleErrorMax, "angle_error_max"}, {schema::PartFlipped, "flipped"},
    {schema::PartSeconds, "seconds"}, {schema::PartNote, "note"}};
  json parts = json::array();
  for (std::size_t p = 0; p < landmarks.size(); ++p)
  {
    const int q =
      static_cast<int>(aligned->GetFieldData()->GetArray(schema::PartPartner)->GetComponent(p, 0));
    json part;
    part["source_part"] = p;
    part["target_part"] = q;
    part["landmarks"] = landmarks[p];
    part["source_flattening"] = partFigures(job->GetFlatSource(), static_cast<int>(p), flattening);
    part["target_flattening"] = partFigures(job->GetFlatTarget(), q, flattening);
    const bool sourceGave =
      aligned->GetFieldData()->GetArray(schema::PartGaveBoundary)->GetComponent(p, 0) > 0;
    part["boundary_from"] = sourceGave ? "source" : "target";
    part["boundary_transfer"] =
      partFigures(sourceGave ? alignedTarget : aligned, sourceGave ? q : static_cast<int>(p),
        {{schema::PartTransferFlipped, "flipped"},
          {schema::PartTransferRepaired, "repaired_vertices"},
          {schema::PartTransferLiftedEars, "lifted_ears"},
          {schema::PartTransferCommonDisk, "common_disk"},
          {schema::PartTransferUntangled, "untangled"},
          {schema::PartTransferOpenedBoundary, "opened_boundary"}});
    part["cage"] = partFigures(aligned, static_cast<int>(p),
      {{schema::PartInteriorLandmarks, "interior_landmarks"},
        {schema::PartCageVertices, "cage_vertices"}, {schema::PartCageTriangles, "cage_triangles"},
        {schema::PartCageSteinerVertices, "steiner_vertices"},
        {schema::PartCageSplitTriangles, "split_triangles"},
        {schema::PartCageSplitPoints, "split_points"}, {schema::PartCageSteps, "steps"},
        {schema::PartCageFlipped, "flipped"}, {schema::PartCageConverged, "converged"},
        {schema::PartLandmarkResidualBefore, "landmark_residual_before"},
        {schema::PartLandmarkResidualAfter, "landmark_residual_after"}});
    part["refinement"] =
      job->GetRefine() ? refinementReport(aligned, static_cast<int>(p)) : json(nullptr);
    parts.push_back(part);
  }
  return parts;
}

json extractionReport(vtkPolyData* mapped)
{
  json figures = json::object();
  vtkFieldData* field = mapped->GetFieldData();
  for (int a = 0; a < field->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = field->GetArray(a);
    if (array && array->GetNumberOfTuples() == 1 && array->GetName())
    {
      figures[array->GetName()] = array->GetComponent(0, 0);
    }
  }
  return figures;
}

/// The parameters the job ran with, named as the Python keywords and valued
/// as the command line's options.
json parametersReport(vtkDCDenseCorrespondence* job)
{
  static const char* const references[] = {"lower-distortion", "source", "target"};
  return json{{"geodesic_method",
                job->GetGeodesicMethod() == vtkDCPathCutter::SMOOTH ? "smooth" : "edge-dijkstra"},
    {"allow_non_disk_parts", job->GetAllowNonDiskParts()},
    {"automatic_slits", job->GetAutomaticSlits()}, {"fill_holes", job->GetFillHoles()},
    {"snap", job->GetSnap()}, {"maximum_iterations", job->GetMaximumIterations()},
    {"minimum_angle", job->GetMinimumAngle()}, {"maximum_angle", job->GetMaximumAngle()},
    {"reference", references[job->GetReference()]}, {"maximum_steps", job->GetMaximumSteps()},
    {"refine", job->GetRefine()},
    {"refinement_maximum_iterations", job->GetRefinementMaximumIterations()},
    {"refinement_relative_decrease", job->GetRefinementRelativeDecrease()},
    {"outside_tolerance",
      job->GetOutsideTolerance() == VTK_DOUBLE_MAX ? json("off")
                                                   : json(job->GetOutsideTolerance())}};
}

json meshReport(vtkPolyData* mapped, vtkPolyData* aligned)
{
  json holes = json::array();
  if (vtkDataArray* edges = aligned->GetFieldData()->GetArray(schema::FilledHoleEdges))
  {
    for (vtkIdType h = 0; h < edges->GetNumberOfTuples(); ++h)
    {
      holes.push_back(static_cast<int>(edges->GetComponent(h, 0)));
    }
  }
  return json{{"points", mapped->GetNumberOfPoints()}, {"triangles", mapped->GetNumberOfCells()},
    {"filled_hole_edges", holes}};
}
} // namespace

json jobReport(vtkDCDenseCorrespondence* job)
{
  json stages = json::array();
  for (int s = 0; s < vtkDCDenseCorrespondence::NUMBER_OF_STAGES; ++s)
  {
    stages.push_back(
      {{"stage", vtkDCDenseCorrespondence::GetStageName(s)}, {"seconds", job->GetStageSeconds(s)}});
  }
  return json{{"format", "densecorr-report"}, {"version", 1},
    {"source", meshReport(job->GetSourceOutput(), job->GetAlignedSource())},
    {"target", meshReport(job->GetTargetOutput(), job->GetAlignedTarget())},
    {"parameters", parametersReport(job)}, {"automatic_open_paths", job->GetAutomaticOpenPaths()},
    {"stages", stages}, {"parts", partsReport(job)},
    {"map_refinement",
      job->GetRefine() ? refinementReport(job->GetAlignedSource(), -1) : json(nullptr)},
    {"flipped_triangles",
      {{"source", flippedTriangles(job->GetAlignedSource())},
        {"target", flippedTriangles(job->GetAlignedTarget())}}},
    {"extraction",
      {{"source_to_target", extractionReport(job->GetSourceOutput())},
        {"target_to_source", extractionReport(job->GetTargetOutput())}}}};
}

} // namespace densecorr::vtk
