// SPDX-License-Identifier: GPL-3.0-or-later
#include "BatchShapeModel.h"

#include "Output.h"
#include "Pictures.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/ShapeModel.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <limits>
#include <sstream>

namespace densecorr::app
{

namespace
{
namespace fs = std::filesystem;
using json = nlohmann::json;

/// The template's points at target `id`'s shape: their images on it.
Points registeredShape(const fs::path& directory, const std::string& id)
{
  const fs::path file = directory / id / "source_to_target.vtp";
  return densecorr::vtk::schema::readMeshMap(densecorr::vtk::readMesh(file.string()), "Target",
    std::numeric_limits<int>::max(), file.string())
    .point;
}

/// The template's mesh with its points moved to `shape`.
vtkSmartPointer<vtkPolyData> meshAt(const TriangleMesh& templateMesh, const Points& shape)
{
  return densecorr::vtk::toPolyData(TriangleMesh{shape, templateMesh.triangles});
}

std::string modesTable(const ShapeModel& model)
{
  std::ostringstream table;
  table.precision(17);
  table << "mode,variance,standard_deviation,explained_fraction\n";
  for (int k = 0; k < model.modeCount(); ++k)
  {
    table << k + 1 << "," << model.variances[k] << "," << std::sqrt(model.variances[k]) << ","
          << model.explainedFractions[k] << "\n";
  }
  return table.str();
}

std::string scoresTable(const ShapeModel& model, const std::vector<std::string>& ids)
{
  std::ostringstream table;
  table.precision(17);
  table << "id";
  for (int k = 0; k < model.modeCount(); ++k)
  {
    table << ",mode_" << k + 1;
  }
  table << "\n";
  for (int s = 0; s < model.shapeCount(); ++s)
  {
    table << ids[s];
    for (int k = 0; k < model.modeCount(); ++k)
    {
      table << "," << model.scores(s, k);
    }
    table << "\n";
  }
  return table.str();
}

/// The mean and the first three modes at -2 and +2 standard deviations, a
/// mode per row.
void drawModes(
  const std::string& fileName, const ShapeModel& model, const TriangleMesh& templateMesh)
{
  std::vector<vtkSmartPointer<vtkPolyData>> kept;
  std::vector<std::vector<vtkPolyData*>> meshes;
  std::vector<std::vector<std::string>> labels;
  for (int k = 0; k < std::min(3, model.modeCount()); ++k)
  {
    meshes.emplace_back();
    labels.emplace_back();
    for (const double sd : {-2.0, 0.0, 2.0})
    {
      kept.push_back(meshAt(templateMesh, shapeAlongMode(model, k, sd)));
      meshes.back().push_back(kept.back());
      std::ostringstream label;
      label.precision(3);
      label << "mode " << k + 1 << " (" << 100.0 * model.explainedFractions[k] << "%)"
            << (sd == 0.0     ? ": mean"
                   : sd < 0.0 ? ": -2 sd"
                              : ": +2 sd");
      labels.back().push_back(label.str());
    }
  }
  writeMeshGrid(fileName, meshes, labels);
}

/// One alignment's model, written into `variant` of the staged directory.
json writeVariant(const StagedOutput& output, const std::string& variant,
  const std::vector<Points>& shapes, const std::vector<std::string>& ids,
  const TriangleMesh& templateMesh, bool allowScaling, bool pictures)
{
  ProcrustesOptions procrustes;
  procrustes.allowScaling = allowScaling;
  const ProcrustesAlignment alignment = alignProcrustes(shapes, procrustes);
  const ShapeModel model = buildShapeModel(alignment.aligned);
  fs::create_directories(output.file(variant));
  const auto write = [&](const std::string& name, vtkPolyData* mesh)
  {
    const std::string file = variant + "/" + name;
    densecorr::vtk::writePolyData(mesh, output.file(file).string(), output.shownName(file));
  };
  write("mean.vtp", meshAt(templateMesh, model.mean));
  for (int k = 0; k < std::min(3, model.modeCount()); ++k)
  {
    for (const double sd : {-2.0, 2.0})
    {
      write("mode_" + std::to_string(k + 1) + (sd < 0 ? "_minus" : "_plus") + "_2sd.vtp",
        meshAt(templateMesh, shapeAlongMode(model, k, sd)));
    }
  }
  output.writeText(variant + "/modes.csv", modesTable(model));
  output.writeText(variant + "/scores.csv", scoresTable(model, ids));
  if (pictures && model.modeCount() > 0)
  {
    drawModes(output.file(variant + "/modes.png").string(), model, templateMesh);
  }
  json figures = {{"modes", model.modeCount()}, {"procrustes_iterations", alignment.iterations},
    {"procrustes_converged", alignment.converged}, {"explained_fractions", json::array()}};
  for (int k = 0; k < model.modeCount(); ++k)
  {
    figures["explained_fractions"].push_back(model.explainedFractions[k]);
  }
  return figures;
}
} // namespace

json writeShapeModel(const fs::path& directory, const std::vector<std::string>& mappedIds,
  vtkPolyData* templatePolyData, bool pictures)
{
  if (mappedIds.size() < 2)
  {
    throw Error("the shape model needs at least two mapped targets, there are " +
      std::to_string(mappedIds.size()));
  }
  std::vector<Points> shapes;
  for (const std::string& id : mappedIds)
  {
    shapes.push_back(registeredShape(directory, id));
  }
  const TriangleMesh templateMesh =
    densecorr::vtk::toTriangleMesh(templatePolyData, "the template");
  StagedOutput output(directory / "shape_model", StagedOutput::Kind::Directory);
  json figures = {{"shapes", mappedIds.size()},
    {"rigid", writeVariant(output, "rigid", shapes, mappedIds, templateMesh, false, pictures)},
    {"similarity",
      writeVariant(output, "similarity", shapes, mappedIds, templateMesh, true, pictures)}};
  output.commit();
  return figures;
}

} // namespace densecorr::app
