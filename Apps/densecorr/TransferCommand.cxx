// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr transfer and densecorr morph: what a map is for, from the files
// that densecorr map writes.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Progress.h"

#include "vtkDCAttributeTransfer.h"
#include "vtkDCMeshReader.h"
#include "vtkDCMorph.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace densecorr::app
{

const char* const transferUsage =
  "usage: densecorr transfer MAPDIR --from source|target --mesh MESH [--arrays A,B,...]\n"
  "                          [--uv] --output OUT.vtp\n"
  "\n"
  "Carries point and cell arrays through the map in MAPDIR (as 'densecorr map'\n"
  "writes it) from one mesh to the other. MESH is the --from mesh itself (same\n"
  "points, same triangles) with the arrays to carry, e.g. a .vtp with segment\n"
  "labels or a thickness. Point arrays are interpolated at each image (integer\n"
  "arrays, labels, take the nearest corner's value instead: never a blend), cell\n"
  "arrays come from the triangle under the image of each triangle's centre.\n"
  "--arrays names those to carry (default: every numeric point and cell array).\n"
  "--uv carries MESH's texture coordinates (and only them, unless --arrays names\n"
  "others), interpolated, as OUT.vtp's texture coordinates: a textured mesh gives\n"
  "its texture to the other. MESH must have them: point TCoords of a .vtp or .vtk,\n"
  "or an .obj whose faces give each vertex one vt (not one with texture seams).\n"
  "OUT.vtp is the other mesh with the arrays.\n";

const char* const morphUsage =
  "usage: densecorr morph MAPDIR --from source|target [--blend T] --output OUT.vtp\n"
  "\n"
  "The --from mesh of the map in MAPDIR at the other mesh's shape: each point\n"
  "moved to (1 - T) x + T image, T from 0 to 1 (default 1, all the way). With\n"
  "--from source and T = 1, the source's connectivity laid onto the target:\n"
  "the registered template.\n";

namespace
{
/// The mapping file of MAPDIR whose points are those of `side`'s mesh.
std::string mappingFileOf(const std::string& directory, const std::string& side)
{
  const std::filesystem::path file = std::filesystem::path(directory) /
    (side == "source" ? "source_to_target.vtp" : "target_to_source.vtp");
  if (!std::filesystem::is_regular_file(file))
  {
    throw Error(directory + " has no " + file.filename().string() +
      ": give the --output directory of 'densecorr map'");
  }
  return file.string();
}

std::string otherSide(const std::string& side)
{
  return side == "source" ? "target" : "source";
}

/// Updates `filter` with its progress and warnings shown, throwing its error
/// named after `what`.
void run(vtkDCAlgorithm* filter, const std::string& label, const std::string& what)
{
  Progress progress;
  progress.watch(filter, label);
  filter->Update();
  progress.finish();
  if (*filter->GetLastError())
  {
    throw Error(what + ": " + filter->GetLastError());
  }
}

std::vector<std::string> commaList(const std::string& text)
{
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string name; std::getline(in, name, ',');)
  {
    if (name.empty())
    {
      throw UsageError{"--arrays '" + text + "' has an empty name"};
    }
    names.push_back(name);
  }
  return names;
}

/// Throws unless `mesh` has the points (within round-off of the file
/// formats) and triangles of `mapped`, the mapping file of the mesh it
/// claims to be.
void requireSameMesh(
  vtkPolyData* mesh, vtkPolyData* mapped, const std::string& meshFile, const std::string& side)
{
  const bool sameCounts = mesh->GetNumberOfPoints() == mapped->GetNumberOfPoints() &&
    mesh->GetNumberOfCells() == mapped->GetNumberOfCells();
  double largest = 0.0;
  for (vtkIdType i = 0; sameCounts && i < mesh->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    mesh->GetPoint(i, a);
    mapped->GetPoint(i, b);
    largest =
      std::max({largest, std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
  }
  if (!sameCounts || largest > 1e-6 * mapped->GetLength())
  {
    throw Error(meshFile + " is not the " + side + " mesh of the map: it has " +
      std::to_string(mesh->GetNumberOfPoints()) + " points and " +
      std::to_string(mesh->GetNumberOfCells()) + " cells, the " + side + " " +
      std::to_string(mapped->GetNumberOfPoints()) + " and " +
      std::to_string(mapped->GetNumberOfCells()) +
      (sameCounts ? ", but its points are elsewhere" : ""));
  }
}

/// Throws unless `mesh` has texture coordinates for --uv, saying why not
/// where the reader knows (an .obj with a texture seam).
void requireTextureCoordinates(vtkPolyData* mesh, const std::string& meshFile)
{
  if (mesh->GetPointData()->GetTCoords())
  {
    return;
  }
  auto* why = vtkStringArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray(vtkDCMeshReader::GetTextureCoordinatesProblemName()));
  throw Error(meshFile + " has no texture coordinates (point TCoords) for --uv" +
    (why && why->GetNumberOfValues() > 0
        ? ": " + why->GetValue(0)
        : std::string(": give a .vtp or .vtk with point TCoords, or an .obj whose faces give "
                      "each vertex one vt")));
}

std::string directoryArgument(const CommandLine& line)
{
  if (line.positional().size() != 1)
  {
    throw UsageError{"expected one MAPDIR, the output directory of 'densecorr map'"};
  }
  return line.positional()[0];
}
} // namespace

int runTransfer(const std::vector<std::string>& args)
{
  const CommandLine line(args, {"from", "mesh", "arrays", "output"}, {"uv"});
  const std::string directory = directoryArgument(line);
  line.required("from");
  const std::string from = line.choice("from", {"source", "target"}, "source");
  const std::string meshFile = line.required("mesh");
  requireDistinctFiles({{"--mesh", meshFile}}, {{"--output", line.required("output")}});
  StagedOutput output(line.required("output"), StagedOutput::Kind::File);
  vtkNew<vtkDCAttributeTransfer> transfer;
  const auto mesh = densecorr::vtk::readMesh(meshFile);
  if (line.has("uv"))
  {
    requireTextureCoordinates(mesh, meshFile);
  }
  transfer->SetTransferTextureCoordinates(line.has("uv"));
  requireSameMesh(mesh, densecorr::vtk::readMesh(mappingFileOf(directory, from)), meshFile, from);
  transfer->SetMeshData(mesh);
  const auto mapped = densecorr::vtk::readMesh(mappingFileOf(directory, otherSide(from)));
  transfer->SetMapData(mapped);
  for (const std::string& name : commaList(line.value("arrays", "")))
  {
    transfer->AddArrayName(name.c_str());
  }
  run(transfer, "carrying arrays", meshFile);
  vtkPolyData* result = transfer->GetOutput();
  densecorr::vtk::writePolyData(result, output.staging().string(), output.shownName());
  output.commit();
  std::cout << "carried "
            << result->GetPointData()->GetNumberOfArrays() -
      mapped->GetPointData()->GetNumberOfArrays()
            << " point and "
            << result->GetCellData()->GetNumberOfArrays() -
      mapped->GetCellData()->GetNumberOfArrays()
            << " cell arrays onto the " << otherSide(from) << ": " << output.destination().string()
            << "\n";
  return 0;
}

int runMorph(const std::vector<std::string>& args)
{
  const CommandLine line(args, {"from", "blend", "output"}, {});
  const std::string directory = directoryArgument(line);
  line.required("from");
  const std::string from = line.choice("from", {"source", "target"}, "source");
  StagedOutput output(line.required("output"), StagedOutput::Kind::File);
  vtkNew<vtkDCMorph> morph;
  morph->SetInputData(densecorr::vtk::readMesh(mappingFileOf(directory, from)));
  morph->SetBlend(line.real("blend", 1.0, 0.0, 1.0));
  run(morph, "morphing", directory);
  densecorr::vtk::writePolyData(morph->GetOutput(), output.staging().string(), output.shownName());
  output.commit();
  std::cout << "the " << from << " at blend " << morph->GetBlend() << " towards the "
            << otherSide(from) << ": " << output.destination().string() << "\n";
  return 0;
}

} // namespace densecorr::app
