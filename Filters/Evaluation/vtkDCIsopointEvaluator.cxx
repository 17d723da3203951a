// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCIsopointEvaluator.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/GeodesicDistance.h"
#include "densecorr/GroundTruth.h"
#include "densecorr/Isopoints.h"
#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"
#include "densecorr/MeshValidation.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDCIsopointEvaluator);

namespace
{
using densecorr::Error;
using densecorr::MeshMap;
using densecorr::TriangleMesh;

TriangleMesh readMesh(vtkPolyData* polyData, const std::string& what)
{
  if (!polyData || polyData->GetNumberOfPolys() == 0)
  {
    throw Error(what + ": no triangles (expected " + what + ".vtp of a mapping directory)");
  }
  return densecorr::vtk::toTriangleMesh(densecorr::vtk::triangulateInOrder(polyData), what);
}

std::vector<densecorr::SurfacePoint> imagesOf(const MeshMap& map)
{
  std::vector<densecorr::SurfacePoint> images(static_cast<std::size_t>(map.triangle.size()));
  for (Eigen::Index v = 0; v < map.triangle.size(); ++v)
  {
    images[v].triangle = map.triangle[v];
    images[v].barycentric = map.barycentric.row(v).transpose();
  }
  return images;
}

/// RGB from the position in the mesh's bounding box: nearby points get
/// nearby colours, so a map's distortion shows as smeared colours.
Eigen::MatrixXd positionColours(const TriangleMesh& mesh)
{
  const Eigen::RowVector3d low = mesh.points.colwise().minCoeff();
  const Eigen::RowVector3d size =
    (mesh.points.colwise().maxCoeff() - low).cwiseMax(std::numeric_limits<double>::min());
  return (mesh.points.rowwise() - low).array().rowwise() / size.array();
}

vtkSmartPointer<vtkUnsignedCharArray> colourArray(const Eigen::MatrixXd& colours)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("VertexColor");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(colours.rows());
  for (Eigen::Index v = 0; v < colours.rows(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      array->SetComponent(v, k, std::round(255.0 * std::clamp(colours(v, k), 0.0, 1.0)));
    }
  }
  return array;
}

/// Point cloud with one vertex cell per point.
vtkSmartPointer<vtkPolyData> pointCloud(const std::vector<Eigen::Vector3d>& points)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataTypeToDouble();
  vtkNew<vtkCellArray> vertices;
  for (const auto& p : points)
  {
    const vtkIdType id = coordinates->InsertNextPoint(p.data());
    vertices->InsertNextCell(1, &id);
  }
  cloud->SetPoints(coordinates);
  cloud->SetVerts(vertices);
  return cloud;
}

void addIsopointArrays(vtkPolyData* cloud, const densecorr::IsopointEvaluation& result)
{
  densecorr::Indices isocurve(result.sourceIsopoints.size());
  for (std::size_t i = 0; i < result.sourceIsopoints.size(); ++i)
  {
    isocurve[i] = result.sourceIsopoints[i].isocurve;
  }
  cloud->GetPointData()->AddArray(densecorr::vtk::doubleArray("IsopointError", result.errors));
  cloud->GetPointData()->AddArray(densecorr::vtk::intArray("Isocurve", isocurve));
}

densecorr::DistanceMethod coreDistanceMethod(int method)
{
  switch (method)
  {
    case vtkDCIsopointEvaluator::EXACT:
      return densecorr::DistanceMethod::Exact;
    case vtkDCIsopointEvaluator::HEAT:
      return densecorr::DistanceMethod::Heat;
    default:
      return densecorr::DistanceMethod::Automatic;
  }
}

void addValue(vtkFieldData* field, const char* name, double value)
{
  field->AddArray(densecorr::vtk::doubleArray(name, Eigen::VectorXd::Constant(1, value)));
}
} // namespace

vtkDCIsopointEvaluator::vtkDCIsopointEvaluator()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(4);
}

int vtkDCIsopointEvaluator::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port < 2)
  {
    return this->Superclass::FillInputPortInformation(port, info);
  }
  return FillLandmarkPortInformation(info);
}

vtkDCIsopointEvaluator::~vtkDCIsopointEvaluator()
{
  this->SetLandmarkFileName(nullptr);
  this->SetSeedLandmark(nullptr);
  this->SetGroundTruthFileName(nullptr);
}

namespace
{
densecorr::SurfacePoint seedAtVertex(const TriangleMesh& source, vtkIdType vertex)
{
  densecorr::SurfacePoint seed;
  seed.vertex = static_cast<int>(std::max<vtkIdType>(vertex, 0));
  if (seed.vertex >= source.vertexCount())
  {
    throw Error("vtkDCIsopointEvaluator: SeedVertex " + std::to_string(seed.vertex) +
      " is not a point of the source (" + std::to_string(source.vertexCount()) + " points)");
  }
  for (int f = 0; f < source.triangleCount() && seed.triangle < 0; ++f)
  {
    if ((source.triangles.row(f).array() == seed.vertex).any())
    {
      seed.triangle = f;
    }
  }
  if (seed.triangle < 0)
  {
    throw Error("vtkDCIsopointEvaluator: seed vertex " + std::to_string(seed.vertex) +
      " is used by no triangle of the source");
  }
  return seed;
}
} // namespace

std::optional<densecorr::LandmarkFile> vtkDCIsopointEvaluator::SeedLandmarks(
  vtkInformationVector** inputVector) const
{
  if (const auto onPort = densecorr::vtk::schema::readLandmarkPort(
        inputVector, 2, "vtkDCIsopointEvaluator: the source landmarks (input 2)"))
  {
    return densecorr::landmarkFileOf(*onPort);
  }
  if (this->LandmarkFileName && *this->LandmarkFileName)
  {
    return densecorr::readLandmarks(this->LandmarkFileName);
  }
  return std::nullopt;
}

densecorr::SurfacePoint vtkDCIsopointEvaluator::Seed(
  const TriangleMesh& source, vtkInformationVector** inputVector) const
{
  const auto file = this->SeedLandmarks(inputVector);
  if (this->SeedVertex >= 0 || !file)
  {
    return seedAtVertex(source, this->SeedVertex);
  }
  if (file->landmarks.empty())
  {
    throw Error(file->fileName + ": no landmark to use as the seed");
  }
  const std::string name =
    this->SeedLandmark && *this->SeedLandmark ? this->SeedLandmark : file->landmarks.front().name;
  const int index = file->indexOf(name);
  if (index < 0)
  {
    throw Error(file->fileName + ": has no landmark '" + name + "' (SeedLandmark)");
  }
  return densecorr::resolveLandmarks(
    *file, densecorr::Side::Source, source, "source_to_target")[index];
}

namespace
{
void fillSourceIsopoints(const TriangleMesh& source, const densecorr::SurfacePoint& seed,
  const densecorr::IsopointEvaluation& result, vtkPolyData* sourcePoints)
{
  std::vector<Eigen::Vector3d> positions;
  for (const auto& p : result.sourceIsopoints)
  {
    positions.push_back(p.position);
  }
  sourcePoints->ShallowCopy(pointCloud(positions));
  addIsopointArrays(sourcePoints, result);
  vtkFieldData* summary = sourcePoints->GetFieldData();
  const auto statistics = densecorr::summarizeErrors(result.errors);
  summary->AddArray(densecorr::vtk::doubleArray("IsocurveLevels", result.levels));
  addValue(summary, "IsopointErrorMean", statistics.mean);
  addValue(summary, "IsopointErrorMedian", statistics.median);
  addValue(summary, "IsopointErrorMax", statistics.max);
  addValue(summary, "SourceArea", densecorr::surfaceArea(source));
  summary->AddArray(
    densecorr::vtk::doubleArray("SeedPoint", densecorr::position(source, seed).transpose()));
}

void fillTargetIsopoints(const densecorr::IsopointEvaluation& result, vtkPolyData* targetPoints)
{
  targetPoints->ShallowCopy(pointCloud(result.targetPositions));
  addIsopointArrays(targetPoints, result);
  const auto count = static_cast<Eigen::Index>(result.targetIsopoints.size());
  densecorr::Indices triangle(count);
  densecorr::Points barycentric(count, 3);
  for (Eigen::Index i = 0; i < count; ++i)
  {
    triangle[i] = result.targetIsopoints[i].triangle;
    barycentric.row(i) = result.targetIsopoints[i].barycentric.transpose();
  }
  targetPoints->GetPointData()->AddArray(densecorr::vtk::idArray("TargetCellId", triangle));
  targetPoints->GetPointData()->AddArray(
    densecorr::vtk::doubleArray("TargetBarycentric", barycentric));
}

/// The target moved onto the source, coloured by the source positions it maps to.
void fillDeformedTarget(const TriangleMesh& source, const TriangleMesh& target,
  const MeshMap& targetToSource, const densecorr::IsopointEvaluation& result, vtkPolyData* deformed)
{
  const Eigen::MatrixXd sourceColours = positionColours(source);
  deformed->ShallowCopy(densecorr::vtk::toPolyData(result.deformed));
  deformed->GetPointData()->AddArray(densecorr::vtk::doubleArray("TargetPosition", target.points));
  Eigen::MatrixXd carriedColours = Eigen::MatrixXd::Zero(target.vertexCount(), 3);
  for (int v = 0; v < target.vertexCount(); ++v)
  {
    for (int k = 0; k < 3 && targetToSource.triangle[v] >= 0; ++k)
    {
      carriedColours.row(v) += targetToSource.barycentric(v, k) *
        sourceColours.row(source.triangles(targetToSource.triangle[v], k));
    }
  }
  deformed->GetPointData()->AddArray(colourArray(carriedColours));
}

/// The source moved onto its images on the target (unmapped points stay).
void fillDeformedSource(const TriangleMesh& source, const MeshMap& sourceToTarget,
  const Eigen::VectorXd& distance, vtkPolyData* deformedSource)
{
  TriangleMesh movedSource = source;
  for (int v = 0; v < source.vertexCount(); ++v)
  {
    if (sourceToTarget.triangle[v] >= 0)
    {
      movedSource.points.row(v) = sourceToTarget.point.row(v);
    }
  }
  deformedSource->ShallowCopy(densecorr::vtk::toPolyData(movedSource));
  deformedSource->GetPointData()->AddArray(colourArray(positionColours(source)));
  deformedSource->GetPointData()->AddArray(densecorr::vtk::doubleArray("SeedDistance", distance));
}

void addGroundTruth(const char* fileName, int sampleSize, const TriangleMesh& source,
  const TriangleMesh& target, const MeshMap& sourceToTarget, vtkPolyData* deformedSource,
  vtkFieldData* summary)
{
  const auto truth = densecorr::readGroundTruth(fileName, source.vertexCount(), target);
  densecorr::GroundTruthOptions truthOptions;
  truthOptions.sampleSize = sampleSize;
  const auto measured =
    densecorr::evaluateGroundTruth(target, imagesOf(sourceToTarget), truth, truthOptions);
  Eigen::VectorXd perVertex =
    Eigen::VectorXd::Constant(source.vertexCount(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < measured.sample.size(); ++i)
  {
    perVertex[measured.sample[i]] = measured.errors[static_cast<Eigen::Index>(i)];
  }
  deformedSource->GetPointData()->AddArray(
    densecorr::vtk::doubleArray("GroundTruthError", perVertex));
  const auto& s = measured.statistics;
  addValue(summary, "GroundTruthErrorMean", s.mean);
  addValue(summary, "GroundTruthErrorMedian", s.median);
  addValue(summary, "GroundTruthErrorP90", s.p90);
  addValue(summary, "GroundTruthErrorMax", s.max);
  addValue(summary, "GroundTruthSampleCount", s.count);
  Eigen::VectorXd within(3);
  for (int k = 0; k < 3; ++k)
  {
    within[k] = s.fractionWithin(densecorr::groundTruthThresholds[k]);
  }
  summary->AddArray(densecorr::vtk::doubleArray("GroundTruthWithin", within));
}
} // namespace

void vtkDCIsopointEvaluator::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* sourceData = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* targetData = vtkPolyData::GetData(inputVector[1], 0);
  const TriangleMesh source = readMesh(sourceData, "source_to_target");
  const TriangleMesh target = readMesh(targetData, "target_to_source");
  const MeshMap sourceToTarget = densecorr::vtk::schema::readMeshMap(
    sourceData, "Target", target.triangleCount(), "source_to_target");
  const MeshMap targetToSource = densecorr::vtk::schema::readMeshMap(
    targetData, "Source", source.triangleCount(), "target_to_source");
  densecorr::requireUsableMesh(source, "source_to_target");
  densecorr::requireUsableMesh(target, "target_to_source");
  const densecorr::SurfacePoint seed = this->Seed(source, inputVector);
  this->UpdateProgress(0.05);
  this->CheckAbortOrThrow();

  const densecorr::SurfaceGeodesics geodesics(source);
  const Eigen::VectorXd distance =
    geodesics.distancesFrom(seed, coreDistanceMethod(this->DistanceMethod));
  this->UpdateProgress(0.4);
  this->CheckAbortOrThrow();
  densecorr::IsopointOptions options;
  options.isocurves = this->NumberOfIsocurves;
  const auto result =
    densecorr::evaluateIsopoints(source, target, sourceToTarget, targetToSource, distance, options);
  this->UpdateProgress(0.6);
  this->CheckAbortOrThrow();

  vtkPolyData* sourcePoints = vtkPolyData::GetData(outputVector, 0);
  fillSourceIsopoints(source, seed, result, sourcePoints);
  fillTargetIsopoints(result, vtkPolyData::GetData(outputVector, 1));
  fillDeformedTarget(source, target, targetToSource, result, vtkPolyData::GetData(outputVector, 2));
  vtkPolyData* deformedSource = vtkPolyData::GetData(outputVector, 3);
  fillDeformedSource(source, sourceToTarget, distance, deformedSource);
  if (this->GroundTruthFileName && *this->GroundTruthFileName)
  {
    addGroundTruth(this->GroundTruthFileName, this->GroundTruthSampleSize, source, target,
      sourceToTarget, deformedSource, sourcePoints->GetFieldData());
  }
}

void vtkDCIsopointEvaluator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const auto text = [](const char* value) { return value && *value ? value : "(none)"; };
  os << indent << "LandmarkFileName: " << text(this->LandmarkFileName) << "\n";
  os << indent << "SeedLandmark: " << text(this->SeedLandmark) << "\n";
  os << indent << "SeedVertex: " << this->SeedVertex << "\n";
  os << indent << "NumberOfIsocurves: " << this->NumberOfIsocurves << "\n";
  os << indent << "DistanceMethod: "
     << (this->DistanceMethod == EXACT     ? "EXACT"
            : this->DistanceMethod == HEAT ? "HEAT"
                                           : "AUTOMATIC")
     << "\n";
  os << indent << "GroundTruthFileName: " << text(this->GroundTruthFileName) << "\n";
  os << indent << "GroundTruthSampleSize: " << this->GroundTruthSampleSize << "\n";
}
