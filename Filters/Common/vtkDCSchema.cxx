// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCSchema.h"

#include "vtkDCPolyDataConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkVariant.h>

#include <iomanip>
#include <sstream>

namespace densecorr::vtk::schema
{

namespace
{
constexpr const char* cutter = "the path cutter (vtkDCPathCutter)";
constexpr const char* flattener = "the ABF flattener (vtkDCABFFlattener)";

/// Where an array lives, for its checks and messages.
struct Place
{
  vtkFieldData* data;
  const char* kind;
  /// The tuples it must have; -1: any number.
  vtkIdType tuples;
};

/// The array `name` of `place`, with `components` components; throws naming
/// `what`, the array and the stage that writes it.
vtkDataArray* required(
  const Place& place, const char* name, int components, const std::string& what, const char* stage)
{
  vtkDataArray* array = place.data->GetArray(name);
  if (!array)
  {
    throw Error(what + ": has no " + place.kind + " array '" + name + "'; run " + stage + " first");
  }
  if (array->GetNumberOfComponents() != components)
  {
    throw Error(what + ": the " + place.kind + " array '" + name + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components, expected " +
      std::to_string(components));
  }
  if (place.tuples >= 0 && array->GetNumberOfTuples() != place.tuples)
  {
    throw Error(what + ": the " + place.kind + " array '" + name + "' has " +
      std::to_string(array->GetNumberOfTuples()) + " tuples, expected " +
      std::to_string(place.tuples));
  }
  return array;
}

std::string number(double value)
{
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

/// The ids of a one-component array, each checked to lie in [lowest, highest]
/// before it is converted (a huge or fractional value is no id).
Indices ids(
  vtkDataArray* array, double lowest, double highest, const std::string& what, const char* name)
{
  Indices values(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    const double value = array->GetComponent(i, 0);
    if (!(value >= lowest && value <= highest) ||
      value != static_cast<double>(static_cast<int>(value)))
    {
      throw Error(what + ": '" + name + "' has the value " + number(value) + " at index " +
        std::to_string(i) + ", outside " + number(lowest) + " to " + number(highest));
    }
    values[i] = static_cast<int>(value);
  }
  return values;
}

Points rows3(vtkDataArray* array)
{
  Points values(array->GetNumberOfTuples(), 3);
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      values(i, k) = array->GetComponent(i, k);
    }
  }
  return values;
}

std::vector<std::string> strings(vtkStringArray* array)
{
  std::vector<std::string> values;
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    values.push_back(array->GetValue(i));
  }
  return values;
}

vtkSmartPointer<vtkStringArray> stringArray(
  const char* name, const std::vector<std::string>& values)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  for (const auto& value : values)
  {
    array->InsertNextValue(value);
  }
  return array;
}

/// A list per element as two arrays: the values, and #elements + 1 offsets.
template <typename Element, typename Value>
void addList(vtkFieldData* field, const char* name, const char* offsetsName,
  const std::vector<Element>& elements, const Value& valuesOf)
{
  Indices offsets(static_cast<Eigen::Index>(elements.size()) + 1);
  offsets[0] = 0;
  using Item = std::decay_t<decltype(valuesOf(elements.front()).front())>;
  std::vector<Item> values;
  for (std::size_t e = 0; e < elements.size(); ++e)
  {
    const auto items = valuesOf(elements[e]);
    values.insert(values.end(), items.begin(), items.end());
    offsets[static_cast<Eigen::Index>(e) + 1] = static_cast<int>(values.size());
  }
  if constexpr (std::is_same_v<Item, std::string>)
  {
    field->AddArray(stringArray(name, values));
  }
  else
  {
    field->AddArray(intArray(
      name, Eigen::Map<const Indices>(values.data(), static_cast<Eigen::Index>(values.size()))));
  }
  field->AddArray(intArray(offsetsName, offsets));
}

Indices indices(const std::vector<int>& values)
{
  return Eigen::Map<const Indices>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void addPartTables(const Segmentation& segmentation, vtkFieldData* field)
{
  const auto& names = segmentation.mesh.landmarkNames;
  field->AddArray(stringArray(LandmarkNames, names));
  addList(field, PartLandmarks, PartLandmarksOffsets, segmentation.parts,
    [&](const CutPart& part)
    {
      std::vector<std::string> partNames;
      for (const int landmark : part.landmarks)
      {
        partNames.push_back(names[landmark]);
      }
      return partNames;
    });
  const auto parts = static_cast<Eigen::Index>(segmentation.parts.size());
  Indices euler(parts), loops(parts), genus(parts);
  for (Eigen::Index p = 0; p < parts; ++p)
  {
    euler[p] = segmentation.parts[p].eulerCharacteristic;
    loops[p] = segmentation.parts[p].boundaryLoops;
    genus[p] = segmentation.parts[p].genus;
  }
  field->AddArray(intArray(PartEulerCharacteristic, euler));
  field->AddArray(intArray(PartBoundaryLoops, loops));
  field->AddArray(intArray(PartGenus, genus));
}

/// The input's triangles and point count travel with the segmented mesh, so
/// that the last stage can express its map on the input meshes.
void addInputMesh(const Segmentation& segmentation, vtkFieldData* field)
{
  const SegmentedMesh& mesh = segmentation.mesh;
  field->AddArray(triangleArray(InputTriangles, mesh.inputTriangles));
  field->AddArray(idArray(InputPointCount, Indices::Constant(1, mesh.inputPoints)));
  vtkNew<vtkIdTypeArray> patchStart;
  patchStart->SetName(HoleFillStart);
  patchStart->SetNumberOfComponents(2);
  patchStart->SetNumberOfTuples(1);
  patchStart->SetTypedComponent(0, 0, mesh.ownPoints);
  patchStart->SetTypedComponent(0, 1, mesh.patchStart);
  field->AddArray(patchStart);
  field->AddArray(intArray(FilledHoleEdges, indices(segmentation.holeEdges)));
}

void fillPaths(const std::vector<CutSegment>& segments, vtkPolyData* paths)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> uncut;
  uncut->SetName(UncutPointId);
  const auto count = static_cast<Eigen::Index>(segments.size());
  Indices from(count), to(count), openPath(count);
  Eigen::VectorXd length(count);
  for (Eigen::Index s = 0; s < count; ++s)
  {
    const auto& segment = segments[s];
    lines->InsertNextCell(segment.points.rows());
    for (Eigen::Index k = 0; k < segment.points.rows(); ++k)
    {
      lines->InsertCellPoint(
        points->InsertNextPoint(segment.points(k, 0), segment.points(k, 1), segment.points(k, 2)));
      uncut->InsertNextValue(segment.uncutPoints[k]);
    }
    from[s] = segment.from;
    to[s] = segment.to;
    length[s] = segment.length;
    openPath[s] = segment.openPath;
  }
  paths->SetPoints(points);
  paths->SetLines(lines);
  paths->GetPointData()->AddArray(uncut);
  paths->GetCellData()->AddArray(intArray(FromLandmark, from));
  paths->GetCellData()->AddArray(intArray(ToLandmark, to));
  paths->GetCellData()->AddArray(doubleArray(Length, length));
  paths->GetCellData()->AddArray(intArray(OpenPath, openPath));
  addList(paths->GetFieldData(), ClosedPaths, ClosedPathsOffsets, segments,
    [](const CutSegment& segment) { return segment.paths; });
}

/// Stage 1's point and cell arrays of `mesh`.
void addStageArrays(const SegmentedMesh& mesh, vtkPolyData* output)
{
  vtkCellData* cells = output->GetCellData();
  cells->AddArray(idArray(PartId, mesh.partOfTriangle));
  cells->AddArray(idArray(InputCellId, mesh.inputTriangleOfTriangle));
  vtkPointData* points = output->GetPointData();
  points->AddArray(idArray(OriginalPointId, mesh.originalPoint));
  points->AddArray(idArray(InputCellId, mesh.inputTriangleOfPoint));
  points->AddArray(doubleArray(InputBarycentric, mesh.inputBarycentric));
  points->AddArray(idArray(UncutPointId, mesh.uncutPoint));
  points->AddArray(intArray(LandmarkId, mesh.landmarkOfPoint));
  cells->SetActiveScalars(PartId);
}

void readInputMesh(vtkFieldData* field, const std::string& what, SegmentedMesh& mesh)
{
  const Place one{field, "field", 1};
  mesh.inputPoints = ids(required(one, InputPointCount, 1, what, cutter), 1,
    static_cast<double>(mesh.pointCount()), what, InputPointCount)[0];
  vtkDataArray* triangles = required({field, "field", -1}, InputTriangles, 3, what, cutter);
  mesh.inputTriangles = toTriangles(triangles);
  if (mesh.inputTriangles.size() > 0 &&
    (mesh.inputTriangles.minCoeff() < 0 || mesh.inputTriangles.maxCoeff() >= mesh.inputPoints))
  {
    throw Error(what + ": InputTriangles uses a point beyond the InputPointCount input points");
  }
  mesh.ownPoints = mesh.inputPoints;
  mesh.patchStart = static_cast<int>(mesh.inputTriangles.rows());
  if (vtkDataArray* start = field->GetArray(HoleFillStart))
  {
    const double points = start->GetComponent(0, 0);
    const double triangles = start->GetNumberOfComponents() == 2 ? start->GetComponent(0, 1) : -1;
    if (start->GetNumberOfComponents() != 2 || start->GetNumberOfTuples() != 1 || points < 1 ||
      points > mesh.inputPoints || triangles < 1 || triangles > mesh.inputTriangles.rows())
    {
      throw Error(what + ": HoleFillStart must be one tuple (points, triangles) within the " +
        "input's InputPointCount and InputTriangles");
    }
    mesh.ownPoints = static_cast<int>(points);
    mesh.patchStart = static_cast<int>(triangles);
  }
}

vtkDataArray* mapArray(
  vtkPolyData* polyData, const std::string& name, int components, const std::string& what)
{
  vtkDataArray* array = polyData->GetPointData()->GetArray(name.c_str());
  if (!array)
  {
    throw densecorr::Error(what + ": has no point array '" + name +
      "'; expected a mapping as `densecorr map` writes it (FORMATS.md)");
  }
  if (array->GetNumberOfComponents() != components ||
    array->GetNumberOfTuples() != polyData->GetNumberOfPoints())
  {
    throw densecorr::Error(what + ": the point array '" + name + "' must have " +
      std::to_string(components) + " component(s) and one tuple per point");
  }
  return array;
}

/// Stage 2's fields, over `mesh` as read from the points: those are planar.
void readFlattening(vtkPolyData* polyData, const std::string& what, SegmentedMesh& mesh)
{
  mesh.planar = mesh.position.leftCols<2>();
  mesh.position = rows3(required(
    {polyData->GetPointData(), "point", mesh.pointCount()}, Position3D, 3, what, flattener));
  vtkFieldData* field = polyData->GetFieldData();
  vtkDataArray* l2 = field->GetArray(PartStretchL2);
  vtkDataArray* linf = field->GetArray(PartStretchLinf);
  if (l2 && linf && l2->GetNumberOfTuples() == linf->GetNumberOfTuples())
  {
    mesh.partStretchL2.resize(l2->GetNumberOfTuples());
    mesh.partStretchLinf.resize(l2->GetNumberOfTuples());
    for (vtkIdType p = 0; p < l2->GetNumberOfTuples(); ++p)
    {
      mesh.partStretchL2[p] = l2->GetComponent(p, 0);
      mesh.partStretchLinf[p] = linf->GetComponent(p, 0);
    }
  }
}
} // namespace

void writeSegmentation(const Segmentation& segmentation, vtkPolyData* segmented, vtkPolyData* paths)
{
  addStageArrays(segmentation.mesh, segmented);
  addPartTables(segmentation, segmented->GetFieldData());
  addInputMesh(segmentation, segmented->GetFieldData());
  fillPaths(segmentation.segments, paths);
}

Indices readPartIds(vtkPolyData* mesh)
{
  const vtkIdType cells = mesh->GetNumberOfCells();
  vtkDataArray* partIds = mesh->GetCellData()->GetArray(PartId);
  if (!partIds)
  {
    return Indices::Zero(cells);
  }
  Indices parts(cells);
  for (vtkIdType f = 0; f < cells; ++f)
  {
    const double id = partIds->GetComponent(f, 0);
    // Every part has a triangle, so no id reaches the cell count: checked
    // before the id sizes anything (a huge one grew the list past 17 GB).
    if (!(id >= 0.0 && id < static_cast<double>(cells)))
    {
      throw Error("cell " + std::to_string(f) + " has the PartId " + number(id) +
        ", outside 0 to " + std::to_string(cells - 1) + " (one part at least per triangle)");
    }
    parts[f] = static_cast<int>(id);
  }
  return parts;
}

SegmentedMesh readSegmentedMesh(vtkPolyData* polyData, const std::string& what, bool flattened)
{
  const TriangleMesh triangles = toTriangleMesh(polyData, what);
  SegmentedMesh mesh;
  mesh.position = triangles.points;
  mesh.triangles = triangles.triangles;
  const Place cells{polyData->GetCellData(), "cell", polyData->GetNumberOfCells()};
  const Place points{polyData->GetPointData(), "point", polyData->GetNumberOfPoints()};
  required(cells, PartId, 1, what, cutter);
  mesh.partOfTriangle = readPartIds(polyData);
  auto* names =
    vtkStringArray::SafeDownCast(polyData->GetFieldData()->GetAbstractArray(LandmarkNames));
  if (!names)
  {
    throw Error(what + ": has no field array '" + LandmarkNames + "'; run " + cutter + " first");
  }
  mesh.landmarkNames = strings(names);
  readInputMesh(polyData->GetFieldData(), what, mesh);
  const double inputTriangles = static_cast<double>(mesh.inputTriangles.rows()) - 1;
  const double landmarks = static_cast<double>(mesh.landmarkNames.size()) - 1;
  const double large = static_cast<double>(std::numeric_limits<int>::max());
  mesh.inputTriangleOfTriangle =
    ids(required(cells, InputCellId, 1, what, cutter), 0, inputTriangles, what, InputCellId);
  mesh.inputTriangleOfPoint =
    ids(required(points, InputCellId, 1, what, cutter), -1, inputTriangles, what, InputCellId);
  mesh.inputBarycentric = rows3(required(points, InputBarycentric, 3, what, cutter));
  mesh.landmarkOfPoint =
    ids(required(points, LandmarkId, 1, what, cutter), -1, landmarks, what, LandmarkId);
  mesh.uncutPoint =
    ids(required(points, UncutPointId, 1, what, cutter), -1, large, what, UncutPointId);
  mesh.originalPoint =
    ids(required(points, OriginalPointId, 1, what, cutter), -1, large, what, OriginalPointId);
  if (flattened)
  {
    readFlattening(polyData, what, mesh);
  }
  return mesh;
}

SegmentedPair readSegmentedPair(vtkPolyData* source, vtkPolyData* target,
  const std::string& sourceName, const std::string& targetName)
{
  SegmentedPair pair;
  pair.source = readSegmentedMesh(source, sourceName, true);
  pair.target = readSegmentedMesh(target, targetName, true);
  if (pair.target.landmarkNames != pair.source.landmarkNames)
  {
    throw Error("the source and target meshes were cut with different landmarks (their "
                "LandmarkNames differ): cut both with the same landmark file");
  }
  pair.pairing = pairParts(
    partLandmarkSets(pair.source), partLandmarkSets(pair.target), pair.source.landmarkNames);
  return pair;
}

void writeLandmarkSet(const MeshLandmarks& landmarks, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> vertices;
  std::vector<std::string> names;
  for (const MeshLandmarks::Point& point : landmarks.points)
  {
    vertices->InsertNextCell(1);
    vertices->InsertCellPoint(points->InsertNextPoint(point.position.data()));
    names.push_back(point.label);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(stringArray(LandmarkName, names));
  const auto pointsOf = [](const MeshLandmarks::Curve& curve) { return curve.points; };
  addList(
    output->GetFieldData(), ClosedPaths, ClosedPathsOffsets, landmarks.closedCurves, pointsOf);
  addList(output->GetFieldData(), OpenPaths, OpenPathsOffsets, landmarks.openCurves, pointsOf);
}

namespace
{
/// The curves in the field arrays `name` and `offsetsName` (both or
/// neither), each called `kind` and its number in messages.
std::vector<MeshLandmarks::Curve> curves(vtkFieldData* field, const char* name,
  const char* offsetsName, const std::string& kind, vtkIdType pointCount, const std::string& what)
{
  vtkDataArray* values = field->GetArray(name);
  vtkDataArray* offsets = field->GetArray(offsetsName);
  std::vector<MeshLandmarks::Curve> result;
  if (!values && !offsets)
  {
    return result;
  }
  if (!values || !offsets || offsets->GetNumberOfTuples() < 1)
  {
    throw Error(what + ": the field arrays '" + name + "' and '" + offsetsName +
      "' come together (the paths' point indices, and where each path starts)");
  }
  const Indices points = ids(values, 0, static_cast<double>(pointCount) - 1, what, name);
  const Indices starts = ids(offsets, 0, static_cast<double>(points.size()), what, offsetsName);
  for (Eigen::Index c = 0; c + 1 < starts.size(); ++c)
  {
    if (starts[c + 1] < starts[c])
    {
      throw Error(what + ": '" + offsetsName + "' decreases at index " + std::to_string(c));
    }
    result.push_back({std::vector<int>(points.data() + starts[c], points.data() + starts[c + 1]),
      kind + " " + std::to_string(c)});
  }
  return result;
}
} // namespace

MeshLandmarks readLandmarkSet(vtkDataSet* points, const std::string& what)
{
  vtkAbstractArray* names = points->GetPointData()->GetAbstractArray(LandmarkName);
  if (!names || names->GetNumberOfComponents() != 1)
  {
    throw Error(what + ": has no point array '" + LandmarkName +
      "' with each point's name; read the landmarks with vtkDCLandmarkReader, or name picked "
      "points with vtkDCPickedLandmarks");
  }
  MeshLandmarks landmarks;
  landmarks.fileName = what;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d position;
    points->GetPoint(i, position.data());
    landmarks.points.push_back(
      {names->GetVariantValue(i).ToString(), position, "point " + std::to_string(i)});
  }
  const vtkIdType count = points->GetNumberOfPoints();
  landmarks.closedCurves =
    curves(points->GetFieldData(), ClosedPaths, ClosedPathsOffsets, "closed path", count, what);
  landmarks.openCurves =
    curves(points->GetFieldData(), OpenPaths, OpenPathsOffsets, "open path", count, what);
  checkMeshLandmarks(landmarks);
  return landmarks;
}

std::optional<MeshLandmarks> readLandmarkPort(
  vtkInformationVector** inputVector, int port, const std::string& what)
{
  if (inputVector[port]->GetNumberOfInformationObjects() == 0)
  {
    return std::nullopt;
  }
  vtkDataSet* points = vtkDataSet::GetData(inputVector[port], 0);
  if (!points)
  {
    throw Error(what + ": is not a data set of points");
  }
  return readLandmarkSet(points, what);
}

PairInputs readPairInputs(vtkInformationVector** inputVector)
{
  PairInputs inputs{triangulateInOrder(vtkPolyData::GetData(inputVector[0], 0)),
    triangulateInOrder(vtkPolyData::GetData(inputVector[1], 0)), {}};
  inputs.segmented = readSegmentedPair(inputs.sourceInput, inputs.targetInput, "source", "target");
  return inputs;
}

std::vector<std::vector<std::string>> readPartLandmarks(vtkFieldData* field)
{
  auto* names = vtkStringArray::SafeDownCast(field->GetAbstractArray(PartLandmarks));
  vtkDataArray* offsets = field->GetArray(PartLandmarksOffsets);
  std::vector<std::vector<std::string>> parts;
  if (!names || !offsets || offsets->GetNumberOfTuples() < 1)
  {
    return parts;
  }
  const Indices starts = ids(offsets, 0, static_cast<double>(names->GetNumberOfValues()),
    "segmented mesh", PartLandmarksOffsets);
  for (Eigen::Index p = 0; p + 1 < starts.size(); ++p)
  {
    std::vector<std::string> part;
    for (int i = starts[p]; i < starts[p + 1]; ++i)
    {
      part.push_back(names->GetValue(i));
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

void writeFlattening(const FlattenedParts& flattening, const Points& position, vtkPolyData* output)
{
  setPlanarPoints(output, flattening.uv);
  output->GetPointData()->AddArray(doubleArray(Position3D, position));
  output->GetCellData()->AddArray(doubleArray(StretchL2, flattening.faceStretchL2));
  output->GetCellData()->AddArray(doubleArray(StretchLinf, flattening.faceStretchLinf));
  output->GetCellData()->AddArray(intArray(Flipped, flattening.flipped));
  const auto parts = static_cast<Eigen::Index>(flattening.parts.size());
  Eigen::VectorXd l2(parts), linf(parts), meanAngle(parts), maxAngle(parts), seconds(parts);
  Indices flipped(parts), degenerate(parts), iterations(parts), converged(parts);
  std::vector<std::string> method, note;
  for (Eigen::Index p = 0; p < parts; ++p)
  {
    const auto& [flat, distortion] = flattening.parts[p];
    l2[p] = distortion.stretchL2;
    linf[p] = distortion.stretchLinf;
    meanAngle[p] = distortion.angleErrorMean;
    maxAngle[p] = distortion.angleErrorMax;
    seconds[p] = flat.seconds;
    flipped[p] = distortion.flippedCount;
    degenerate[p] = distortion.degenerateCount;
    iterations[p] = flat.iterations;
    converged[p] = flat.converged ? 1 : 0;
    method.push_back(flat.method == FlattenMethod::ABF ? "ABF++" : "LSCM");
    note.push_back(flat.note);
  }
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(doubleArray(PartStretchL2, l2));
  field->AddArray(doubleArray(PartStretchLinf, linf));
  field->AddArray(doubleArray(PartAngleErrorMean, meanAngle));
  field->AddArray(doubleArray(PartAngleErrorMax, maxAngle));
  field->AddArray(doubleArray(PartSeconds, seconds));
  field->AddArray(intArray(PartFlipped, flipped));
  field->AddArray(intArray(PartDegenerate, degenerate));
  field->AddArray(intArray(PartIterations, iterations));
  field->AddArray(intArray(PartConverged, converged));
  field->AddArray(stringArray(PartMethod, method));
  field->AddArray(stringArray(PartNote, note));
}

void writeBoundaryTransfer(const BoundaryTransferTable& table, vtkFieldData* field)
{
  field->AddArray(intArray(PartGaveBoundary, table.gaveBoundary));
  field->AddArray(intArray(PartTransferFlipped, table.flipped));
  field->AddArray(intArray(PartTransferRepaired, table.repaired));
  field->AddArray(intArray(PartTransferLiftedEars, table.liftedEars));
  field->AddArray(intArray(PartTransferCommonDisk, table.commonDisk));
  field->AddArray(intArray(PartTransferUntangled, table.untangled));
  field->AddArray(intArray(PartTransferOpenedBoundary, table.openedBoundary));
  field->AddArray(intArray(PartPartner, table.partner));
}

void writeCageTable(const CageTable& table, vtkFieldData* field)
{
  field->AddArray(intArray(PartInteriorLandmarks, table.interiorLandmarks));
  field->AddArray(intArray(PartCageVertices, table.cageVertices));
  field->AddArray(intArray(PartCageTriangles, table.cageTriangles));
  field->AddArray(intArray(PartCageSteinerVertices, table.cageSteinerVertices));
  field->AddArray(intArray(PartCageSplitTriangles, table.splitTriangles));
  field->AddArray(intArray(PartCageSplitPoints, table.splitPoints));
  field->AddArray(intArray(PartCageSteps, table.steps));
  field->AddArray(intArray(PartCageFlipped, table.flipped));
  field->AddArray(intArray(PartCageConverged, table.converged));
  field->AddArray(doubleArray(PartLandmarkResidualBefore, table.residualBefore));
  field->AddArray(doubleArray(PartLandmarkResidualAfter, table.residualAfter));
}

namespace
{
/// The distortion figures of `before` and `after` (one per tuple) as field
/// arrays named `prefix` + figure + Before or After.
void addDistortionFigures(const std::vector<MapDistortion>& before,
  const std::vector<MapDistortion>& after, const std::string& prefix, vtkFieldData* field)
{
  for (const auto& [name, value] : distortionFigures)
  {
    for (const auto* figures : {&before, &after})
    {
      Eigen::VectorXd values(static_cast<Eigen::Index>(figures->size()));
      for (std::size_t p = 0; p < figures->size(); ++p)
      {
        values[static_cast<Eigen::Index>(p)] = (*figures)[p].*value;
      }
      const char* suffix = figures == &before ? BeforeSuffix : AfterSuffix;
      field->AddArray(doubleArray((prefix + name + suffix).c_str(), values));
    }
  }
}
} // namespace

void writeMapRefinement(const RefineMapsResult& result, vtkPolyData* output)
{
  output->GetCellData()->AddArray(doubleArray(MapEnergy, result.after.energy));
  output->GetCellData()->AddArray(doubleArray(MapLogAreaScale, result.after.logAreaScale));
  output->GetCellData()->AddArray(doubleArray(MapConformalDistortion, result.after.conformal));
  const auto parts = static_cast<Eigen::Index>(result.parts.size());
  Indices refined(parts), iterations(parts);
  Eigen::VectorXd seconds(parts);
  std::vector<MapDistortion> before, after;
  for (Eigen::Index p = 0; p < parts; ++p)
  {
    refined[p] = result.parts[p].refined ? 1 : 0;
    iterations[p] = result.parts[p].iterations;
    seconds[p] = result.parts[p].seconds;
    before.push_back(result.parts[p].before);
    after.push_back(result.parts[p].after);
  }
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(intArray(PartRefined, refined));
  field->AddArray(intArray(PartRefinementIterations, iterations));
  field->AddArray(doubleArray(PartRefinementSeconds, seconds));
  addDistortionFigures(before, after, PartPrefix, field);
  addDistortionFigures({result.before.summary()}, {result.after.summary()}, "", field);
}

void writeSegmentedMesh(const SegmentedMesh& mesh, vtkPolyData* output, bool withStageArrays)
{
  setPlanarPoints(output, mesh.planar);
  if (withStageArrays)
  {
    addStageArrays(mesh, output);
    output->GetPointData()->AddArray(doubleArray(Position3D, mesh.position));
  }
}

void writeMapCounts(const PointMap& map, vtkFieldData* field)
{
  const auto count = [&](const char* name, int value)
  { field->AddArray(idArray(name, Indices::Constant(1, value))); };
  count(LocatedPointCount, map.locatedCount);
  count(LandmarkPointCount, map.landmarkCount);
  count(ClosestPointCount, map.closestCount);
  count(BoundaryPointCount, map.boundaryCount);
  count(OffPatchPointCount, map.offPatchCount);
  field->AddArray(
    doubleArray(MaxOutsideDistance, Eigen::VectorXd::Constant(1, map.maxOutsideDistance)));
}

/// The map stored on `polyData` towards the `other` side ("Target" or "Source").
MeshMap readMeshMap(
  vtkPolyData* polyData, const std::string& other, int otherTriangles, const std::string& what)
{
  vtkDataArray* cells = mapArray(polyData, other + CellIdSuffix, 1, what);
  vtkDataArray* weights = mapArray(polyData, other + BarycentricSuffix, 3, what);
  vtkDataArray* points = mapArray(polyData, other + PointSuffix, 3, what);
  const vtkIdType n = polyData->GetNumberOfPoints();
  MeshMap map;
  map.triangle.resize(n);
  map.barycentric.resize(n, 3);
  map.point.resize(n, 3);
  for (vtkIdType v = 0; v < n; ++v)
  {
    // Checked before the conversion: a huge value is no int.
    const double cell = cells->GetComponent(v, 0);
    if (!(cell >= -1 && cell < otherTriangles) ||
      cell != static_cast<double>(static_cast<int>(cell)))
    {
      throw Error(what + ": point " + std::to_string(v) + " has " + other + "CellId " +
        number(cell) + ", not a triangle of the " + (other == "Target" ? "target" : "source") +
        " mesh");
    }
    map.triangle[v] = static_cast<int>(cell);
    for (int k = 0; k < 3; ++k)
    {
      map.barycentric(v, k) = weights->GetComponent(v, k);
      map.point(v, k) = points->GetComponent(v, k);
    }
  }
  return map;
}

std::string mappedOnto(vtkPolyData* polyData, const std::string& what)
{
  const auto has = [&](const char* side)
  { return polyData->GetPointData()->GetArray((std::string(side) + CellIdSuffix).c_str()); };
  if (has("Target") && has("Source"))
  {
    throw Error(what +
      " has both TargetCellId and SourceCellId: give one side's mapping file, "
      "source_to_target.vtp or target_to_source.vtp");
  }
  if (!has("Target") && !has("Source"))
  {
    throw Error(what +
      " is no mapping file: it has no TargetCellId or SourceCellId point array "
      "(source_to_target.vtp and target_to_source.vtp of densecorr map have)");
  }
  return has("Target") ? "Target" : "Source";
}

vtkSmartPointer<vtkPolyData> mappingPolyData(
  const TriangleMesh& mesh, const MeshMap& map, const std::string& other)
{
  auto polyData = toPolyData(mesh);
  vtkPointData* points = polyData->GetPointData();
  points->AddArray(idArray((other + CellIdSuffix).c_str(), map.triangle));
  points->AddArray(doubleArray((other + BarycentricSuffix).c_str(), map.barycentric));
  points->AddArray(doubleArray((other + PointSuffix).c_str(), map.point));
  return polyData;
}

} // namespace densecorr::vtk::schema
