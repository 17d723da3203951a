// SPDX-License-Identifier: GPL-3.0-or-later
#include "CageSplitPair.h"
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/DiskTopology.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCCorrespondenceExtractor.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace
{
namespace dt = densecorr::testing;

double diagonal(vtkPolyData* mesh)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  return std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
    std::pow(bounds[5] - bounds[4], 2));
}

vtkSmartPointer<vtkPolyData> cut(vtkPolyData* mesh, const std::string& landmarks, int side)
{
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(mesh);
  cutter->SetLandmarkFileName(landmarks.c_str());
  cutter->SetSide(side);
  cutter->Update();
  EXPECT_STREQ(cutter->GetLastError(), "");
  return cutter->GetOutput(0);
}

vtkSmartPointer<vtkPolyData> abfFlattened(vtkPolyData* segmented)
{
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputData(segmented);
  flattener->Update();
  EXPECT_STREQ(flattener->GetLastError(), "");
  return flattener->GetOutput();
}

/// `segmented` with planar points `uv` and its 3-D points as Position3D, as
/// a flattener makes it.
vtkSmartPointer<vtkPolyData> withPlanarPoints(vtkPolyData* segmented, const densecorr::Points2& uv)
{
  auto flat = vtkSmartPointer<vtkPolyData>::New();
  flat->DeepCopy(segmented);
  const auto mesh = densecorr::vtk::toTriangleMesh(segmented, "segmented");
  flat->GetPointData()->AddArray(densecorr::vtk::doubleArray("Position3D", mesh.points));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    points->InsertNextPoint(uv(v, 0), uv(v, 1), 0.0);
  }
  flat->SetPoints(points);
  return flat;
}

/// Each part embedded by Tutte's barycentric map, its boundary on a circle by
/// arc length: injective on any disk (Floater 2003), unlike a free-boundary
/// flattening, so the same mesh on both sides must map by the identity.
vtkSmartPointer<vtkPolyData> tutteFlattened(vtkPolyData* segmented)
{
  const auto mesh = densecorr::vtk::toTriangleMesh(segmented, "segmented");
  vtkDataArray* partIds = segmented->GetCellData()->GetArray("PartId");
  densecorr::Points2 uv = densecorr::Points2::Zero(mesh.vertexCount(), 2);
  for (int part = 0; part <= static_cast<int>(partIds->GetRange()[1]); ++part)
  {
    std::vector<int> local(mesh.vertexCount(), -1), global;
    std::vector<Eigen::RowVector3i> faces;
    for (int f = 0; f < mesh.triangleCount(); ++f)
    {
      if (partIds->GetComponent(f, 0) != part)
      {
        continue;
      }
      Eigen::RowVector3i face;
      for (int k = 0; k < 3; ++k)
      {
        int& id = local[mesh.triangles(f, k)];
        if (id < 0)
        {
          id = static_cast<int>(global.size());
          global.push_back(mesh.triangles(f, k));
        }
        face[k] = id;
      }
      faces.push_back(face);
    }
    densecorr::Triangles F(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t t = 0; t < faces.size(); ++t)
    {
      F.row(static_cast<Eigen::Index>(t)) = faces[t];
    }
    const int n = static_cast<int>(global.size());
    const densecorr::Indices loop = densecorr::diskBoundaryLoop(F, n);
    std::vector<double> along(loop.size() + 1, 0.0);
    for (Eigen::Index i = 0; i < loop.size(); ++i)
    {
      along[i + 1] = along[i] +
        (mesh.points.row(global[loop[i]]) - mesh.points.row(global[loop[(i + 1) % loop.size()]]))
          .norm();
    }
    densecorr::Points2 x = densecorr::Points2::Zero(n, 2);
    std::vector<bool> fixed(n, false);
    for (Eigen::Index i = 0; i < loop.size(); ++i)
    {
      const double angle = 2.0 * M_PI * along[i] / along.back();
      x.row(loop[i]) << std::cos(angle), std::sin(angle);
      fixed[loop[i]] = true;
    }
    std::vector<int> unknown(n, -1);
    int unknowns = 0;
    for (int v = 0; v < n; ++v)
    {
      unknown[v] = fixed[v] ? -1 : unknowns++;
    }
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        for (const auto& [a, b] :
          {std::pair{F(f, k), F(f, (k + 1) % 3)}, std::pair{F(f, (k + 1) % 3), F(f, k)}})
        {
          if (unknown[a] < 0)
          {
            continue;
          }
          entries.emplace_back(unknown[a], unknown[a], 1.0);
          if (unknown[b] >= 0)
          {
            entries.emplace_back(unknown[a], unknown[b], -1.0);
          }
          else
          {
            rhs.row(unknown[a]) += x.row(b);
          }
        }
      }
    }
    Eigen::SparseMatrix<double> laplacian(unknowns, unknowns);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
    const Eigen::MatrixX2d interior = solver.solve(rhs);
    for (int v = 0; v < n; ++v)
    {
      if (!fixed[v])
      {
        x.row(v) = interior.row(unknown[v]);
      }
      uv.row(global[v]) = x.row(v);
    }
  }
  return withPlanarPoints(segmented, uv);
}

struct Extraction
{
  vtkNew<vtkDCCorrespondenceExtractor> extractor;
  std::string error;
};

void extract(Extraction& run, vtkPolyData* source, vtkPolyData* target)
{
  run.extractor->SetSourceData(source);
  run.extractor->SetTargetData(target);
  run.extractor->GlobalWarningDisplayOff();
  run.extractor->Update();
  run.extractor->GlobalWarningDisplayOn();
  run.error = run.extractor->GetLastError();
}

/// Every point of `output` maps to a point of the `other` input mesh that its
/// cell and weights give; returns the images.
densecorr::Points expectImagesOnTheOtherMesh(
  vtkPolyData* output, const std::string& prefix, vtkPolyData* other)
{
  auto* cells =
    vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray((prefix + "CellId").c_str()));
  auto* weights = vtkDoubleArray::SafeDownCast(
    output->GetPointData()->GetArray((prefix + "Barycentric").c_str()));
  auto* images =
    vtkDoubleArray::SafeDownCast(output->GetPointData()->GetArray((prefix + "Point").c_str()));
  EXPECT_TRUE(cells && weights && images);
  densecorr::Points result(output->GetNumberOfPoints(), 3);
  if (!cells || !weights || !images)
  {
    return result;
  }
  const double tolerance = 1e-12 * diagonal(other);
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    const vtkIdType cell = cells->GetValue(i);
    EXPECT_GE(cell, 0);
    EXPECT_LT(cell, other->GetNumberOfCells());
    vtkIdType size;
    const vtkIdType* ids;
    other->GetCellPoints(cell, size, ids);
    Eigen::Vector3d image(images->GetTuple3(i));
    Eigen::Vector3d fromWeights = Eigen::Vector3d::Zero();
    double sum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double w = weights->GetTypedComponent(i, k);
      EXPECT_GE(w, 0.0);
      sum += w;
      fromWeights += w * Eigen::Vector3d(other->GetPoint(ids[k]));
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_LT((fromWeights - image).norm(), tolerance) << "point " << i;
    result.row(i) = image.transpose();
  }
  return result;
}

/// The output is the input mesh: same points in the same order, same triangles.
void expectInputMesh(vtkPolyData* output, vtkPolyData* input)
{
  ASSERT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  ASSERT_EQ(output->GetNumberOfCells(), input->GetNumberOfCells());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(Eigen::Vector3d(output->GetPoint(i)), Eigen::Vector3d(input->GetPoint(i))) << i;
  }
  for (vtkIdType f = 0; f < input->GetNumberOfCells(); ++f)
  {
    vtkIdType a, b;
    const vtkIdType *p, *q;
    output->GetCellPoints(f, a, p);
    input->GetCellPoints(f, b, q);
    ASSERT_EQ(a, 3);
    ASSERT_TRUE(std::equal(p, p + 3, q)) << f;
  }
}

vtkIdType fieldValue(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? static_cast<vtkIdType>(array->GetComponent(0, 0)) : -1;
}

/// The mesh's identity map: every image is the point itself.
void expectIdentity(vtkPolyData* input, vtkPolyData* output, const std::string& prefix)
{
  expectInputMesh(output, input);
  const densecorr::Points images = expectImagesOnTheOtherMesh(output, prefix, input);
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    ASSERT_LT(
      (images.row(i) - Eigen::RowVector3d(input->GetPoint(i))).norm(), 1e-9 * diagonal(input))
      << i;
  }
  EXPECT_EQ(fieldValue(output, "ClosestPointCount"), 0);
  EXPECT_EQ(output->GetFieldData()->GetArray("MaxOutsideDistance")->GetComponent(0, 0), 0.0);
}

/// Points of a part that a triangle of the same part not their own covers
/// in the plane: there a flattening folds over, and no map can be told apart.
std::vector<bool> coveredPoints(vtkPolyData* flat)
{
  const auto mesh = densecorr::vtk::toTriangleMesh(flat, "flat");
  vtkDataArray* partIds = flat->GetCellData()->GetArray("PartId");
  std::vector<int> partOfPoint(mesh.vertexCount(), -1);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      partOfPoint[mesh.triangles(f, k)] = static_cast<int>(partIds->GetComponent(f, 0));
    }
  }
  std::vector<bool> covered(mesh.vertexCount(), false);
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  { return a.x() * b.y() - a.y() * b.x(); };
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const Eigen::Vector2d a = mesh.points.row(mesh.triangles(f, 0)).head<2>();
    const Eigen::Vector2d b = mesh.points.row(mesh.triangles(f, 1)).head<2>();
    const Eigen::Vector2d c = mesh.points.row(mesh.triangles(f, 2)).head<2>();
    const double area = cross(b - a, c - a);
    for (int v = 0; v < mesh.vertexCount() && area != 0.0; ++v)
    {
      const Eigen::Vector2d p = mesh.points.row(v).head<2>();
      const bool own = (mesh.triangles.row(f).array() == v).any();
      if (!own && partOfPoint[v] == partIds->GetComponent(f, 0) &&
        std::min({cross(b - p, c - p) / area, cross(c - p, a - p) / area,
          cross(a - p, b - p) / area}) >= -1e-9)
      {
        covered[v] = true;
      }
    }
  }
  return covered;
}

/// The unit square as a grid with jittered interior, on a tilted plane in 3-D.
densecorr::TriangleMesh tiltedSquare(int n, unsigned seed, densecorr::Points2& uv)
{
  densecorr::TriangleMesh mesh = dt::grid(n, n, 1.0 / n);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-0.15 / n, 0.15 / n);
  uv = mesh.points.leftCols<2>();
  for (int j = 1; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      uv.row(j * (n + 1) + i) += Eigen::RowVector2d(shift(random), shift(random));
    }
  }
  Eigen::Matrix<double, 3, 2> A;
  A << 2.0, 0.5, 0.3, 1.0, 1.0, -0.7;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    mesh.points.row(v) = (A * uv.row(v).transpose()).transpose() + Eigen::RowVector3d(1, 2, 3);
  }
  return mesh;
}
} // namespace

TEST(vtkDCCorrespondenceExtractor, FlattenedSphereMapsToItselfWithTheFormatsArrays)
{
  auto sphere = densecorr::vtk::readMesh(dt::cgalMeshPath("sphere"));
  auto flat = abfFlattened(cut(sphere, dt::testingDataPath("sphere.landmarks.json"), 0));
  Extraction run;
  extract(run, flat, flat);
  ASSERT_EQ(run.error, "");
  vtkPolyData* forward = run.extractor->GetSourceOutput();
  vtkPolyData* backward = run.extractor->GetTargetOutput();
  expectIdentity(sphere, forward, "Target");
  expectIdentity(sphere, backward, "Source");
  EXPECT_EQ(fieldValue(forward, "LocatedPointCount") + fieldValue(forward, "BoundaryPointCount") +
      fieldValue(forward, "LandmarkPointCount"),
    flat->GetNumberOfPoints());
  EXPECT_EQ(fieldValue(forward, "LandmarkPointCount"), 2); // north and south
  EXPECT_GT(fieldValue(forward, "BoundaryPointCount"), 10);

  // FORMATS.md: names, types, components, written binary and read back alike.
  const std::string file = dt::outputPath("sphere_source_to_target.vtp");
  densecorr::vtk::writePolyData(forward, file);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* read = reader->GetOutput();
  expectInputMesh(read, sphere);
  vtkPointData* data = read->GetPointData();
  ASSERT_EQ(data->GetNumberOfArrays(), 3);
  auto* cells = vtkIdTypeArray::SafeDownCast(data->GetArray("TargetCellId"));
  auto* weights = vtkDoubleArray::SafeDownCast(data->GetArray("TargetBarycentric"));
  auto* points = vtkDoubleArray::SafeDownCast(data->GetArray("TargetPoint"));
  ASSERT_TRUE(cells && weights && points);
  EXPECT_EQ(cells->GetNumberOfComponents(), 1);
  EXPECT_EQ(weights->GetNumberOfComponents(), 3);
  EXPECT_EQ(points->GetNumberOfComponents(), 3);
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(
      cells->GetValue(i), forward->GetPointData()->GetArray("TargetCellId")->GetComponent(i, 0));
    ASSERT_EQ(Eigen::Vector3d(points->GetTuple3(i)),
      Eigen::Vector3d(forward->GetPointData()->GetArray("TargetPoint")->GetTuple3(i)));
  }
  EXPECT_NE(backward->GetPointData()->GetArray("SourceCellId"), nullptr);

  std::ostringstream print;
  run.extractor->Print(print);
  EXPECT_NE(print.str().find("OutsideTolerance: 0.01"), std::string::npos);
}

TEST(vtkDCCorrespondenceExtractor, CowWithAnInjectiveFlatteningMapsToItself)
{
  auto cow = densecorr::vtk::readMesh(dt::cgalMeshPath("cow"));
  auto flat = tutteFlattened(cut(cow, dt::testingDataPath("cow_bull.landmarks.json"), 0));
  Extraction run;
  extract(run, flat, flat);
  ASSERT_EQ(run.error, "");
  expectIdentity(cow, run.extractor->GetSourceOutput(), "Target");
  expectIdentity(cow, run.extractor->GetTargetOutput(), "Source");
}

TEST(vtkDCCorrespondenceExtractor, CowThroughTheABFFlattenerMapsToItselfWhereItDoesNotFold)
{
  auto cow = densecorr::vtk::readMesh(dt::cgalMeshPath("cow"));
  auto flat = abfFlattened(cut(cow, dt::testingDataPath("cow_bull.landmarks.json"), 0));
  Extraction run;
  extract(run, flat, flat);
  ASSERT_EQ(run.error, "");
  vtkPolyData* forward = run.extractor->GetSourceOutput();
  expectInputMesh(forward, cow);
  const densecorr::Points images = expectImagesOnTheOtherMesh(forward, "Target", cow);
  const std::vector<bool> covered = coveredPoints(flat);
  int checked = 0;
  for (vtkIdType i = 0; i < cow->GetNumberOfPoints(); ++i)
  {
    if (!covered[i])
    {
      ++checked;
      ASSERT_LT((images.row(i) - Eigen::RowVector3d(cow->GetPoint(i))).norm(), 1e-9 * diagonal(cow))
        << i;
    }
  }
  EXPECT_GT(checked, 0.9 * cow->GetNumberOfPoints());
}

TEST(vtkDCCorrespondenceExtractor, SphereToEllipsoidThroughTheWholePipeline)
{
  // Stages 1-4 as filters, then the extractor: a non-isometric pair (the
  // ellipsoid is the sphere scaled by 0.4, 0.6, 1), landmarks at equal ids.
  const std::string landmarks = dt::testingDataPath("sphere_ellipsoid.landmarks.json");
  auto sphere = densecorr::vtk::readMesh(dt::cgalMeshPath("sphere"));
  auto ellipsoid = densecorr::vtk::readMesh(dt::cgalMeshPath("ellipsoid"));
  vtkNew<vtkDCBoundaryTransfer> transfer;
  transfer->SetSourceData(abfFlattened(cut(sphere, landmarks, 0)));
  transfer->SetTargetData(abfFlattened(cut(ellipsoid, landmarks, 1)));
  vtkNew<vtkDCCageDeformer> cage;
  cage->SetSourceConnection(transfer->GetOutputPort(0));
  cage->SetTargetConnection(transfer->GetOutputPort(1));
  Extraction run;
  run.extractor->SetSourceConnection(cage->GetOutputPort(0));
  run.extractor->SetTargetConnection(cage->GetOutputPort(1));
  run.extractor->Update();
  ASSERT_STREQ(run.extractor->GetLastError(), "");
  vtkPolyData* forward = run.extractor->GetSourceOutput();
  vtkPolyData* backward = run.extractor->GetTargetOutput();
  expectInputMesh(forward, sphere);
  expectInputMesh(backward, ellipsoid);
  const densecorr::Points onEllipsoid = expectImagesOnTheOtherMesh(forward, "Target", ellipsoid);
  const densecorr::Points onSphere = expectImagesOnTheOtherMesh(backward, "Source", sphere);
  // The landmarks, boundary (e0..e4) and interior (the poles), meet exactly.
  for (vtkIdType landmark : {8, 11, 117, 0, 138, 70, 46})
  {
    EXPECT_LT(
      (onEllipsoid.row(landmark) - Eigen::RowVector3d(ellipsoid->GetPoint(landmark))).norm(),
      1e-9 * diagonal(ellipsoid))
      << landmark;
    EXPECT_LT((onSphere.row(landmark) - Eigen::RowVector3d(sphere->GetPoint(landmark))).norm(),
      1e-9 * diagonal(sphere))
      << landmark;
  }
  // Aligned parts: interior points fall inside their partners, up to a few
  // boundary chords that cut a reflex corner.
  for (vtkPolyData* output : {forward, backward})
  {
    EXPECT_LE(fieldValue(output, "ClosestPointCount"), 5);
    EXPECT_LT(output->GetFieldData()->GetArray("MaxOutsideDistance")->GetComponent(0, 0), 1e-3);
  }
}

TEST(vtkDCCorrespondenceExtractor, DifferentTriangulationsOfOneDiskMapByTheIdentity)
{
  // One boundary landmark and no path: each mesh is one part, its whole
  // boundary one arc; the meshes differ in resolution and jitter.
  const std::string landmarks = dt::outputPath("square.landmarks.json");
  std::ofstream(landmarks)
    << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [)"
    << R"({"name": "corner", "source": {"vertex": 0}, "target": {"vertex": 0}}], "closed_paths": []})";
  densecorr::Points2 sourceUV, targetUV;
  auto source = densecorr::vtk::toPolyData(tiltedSquare(10, 1, sourceUV));
  auto target = densecorr::vtk::toPolyData(tiltedSquare(7, 2, targetUV));
  auto sourceCut = cut(source, landmarks, 0);
  auto targetCut = cut(target, landmarks, 1);
  ASSERT_EQ(sourceCut->GetNumberOfPoints(), source->GetNumberOfPoints());
  ASSERT_EQ(targetCut->GetNumberOfPoints(), target->GetNumberOfPoints());
  Extraction run;
  extract(run, withPlanarPoints(sourceCut, sourceUV), withPlanarPoints(targetCut, targetUV));
  ASSERT_EQ(run.error, "");
  const auto forward =
    expectImagesOnTheOtherMesh(run.extractor->GetSourceOutput(), "Target", target);
  const auto backward =
    expectImagesOnTheOtherMesh(run.extractor->GetTargetOutput(), "Source", source);
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    ASSERT_LT(
      (forward.row(i) - Eigen::RowVector3d(source->GetPoint(i))).norm(), 1e-9 * diagonal(source));
  }
  for (vtkIdType i = 0; i < target->GetNumberOfPoints(); ++i)
  {
    ASSERT_LT(
      (backward.row(i) - Eigen::RowVector3d(target->GetPoint(i))).norm(), 1e-9 * diagonal(target));
  }
  EXPECT_EQ(fieldValue(run.extractor->GetSourceOutput(), "BoundaryPointCount"), 40);
  EXPECT_EQ(fieldValue(run.extractor->GetTargetOutput(), "BoundaryPointCount"), 28);
}

TEST(vtkDCCorrespondenceExtractor, MissingArraysAndUnpairedPartsFailNamingTheCause)
{
  auto sphere = densecorr::vtk::readMesh(dt::cgalMeshPath("sphere"));
  const auto expectError = [](const std::string& message, const std::string& part)
  { EXPECT_NE(message.find(part), std::string::npos) << message; };
  {
    Extraction run;
    extract(run, sphere, sphere);
    expectError(run.error, "source mesh: has no cell array 'PartId'; run the path cutter");
    EXPECT_EQ(run.extractor->GetSourceOutput()->GetNumberOfPoints(), 0);
  }
  auto segmented = cut(sphere, dt::testingDataPath("sphere.landmarks.json"), 0);
  {
    Extraction run;
    extract(run, segmented, segmented);
    expectError(run.error, "has no point array 'Position3D'; run the ABF flattener");
  }
  auto flat = abfFlattened(segmented);
  {
    // One part on the target side with every landmark: nothing to pair with.
    auto merged = vtkSmartPointer<vtkPolyData>::New();
    merged->DeepCopy(flat);
    merged->GetCellData()->GetArray("PartId")->Fill(0.0);
    Extraction run;
    extract(run, flat, merged);
    expectError(run.error, "has no target part with the same landmarks");
  }
  {
    auto noTriangles = vtkSmartPointer<vtkPolyData>::New();
    noTriangles->DeepCopy(flat);
    noTriangles->GetFieldData()->RemoveArray("InputTriangles");
    Extraction run;
    extract(run, flat, noTriangles);
    expectError(run.error, "target mesh: has no field array 'InputTriangles'");
  }
}

TEST(vtkDCCorrespondenceExtractor, CageSplitSourceMapsLandmarksOntoTheirPartners)
{
  namespace dt = densecorr::testing;
  dt::CageSplitPair pair;
  vtkNew<vtkDCCorrespondenceExtractor> extractor;
  extractor->SetSourceConnection(pair.cage->GetOutputPort(0));
  extractor->SetTargetConnection(pair.cage->GetOutputPort(1));
  extractor->Update();
  ASSERT_STREQ(pair.cage->GetLastError(), "");
  ASSERT_STREQ(extractor->GetLastError(), "");
  ASSERT_GT(pair.cage->GetSourceOutput()
              ->GetFieldData()
              ->GetArray("PartCageSplitTriangles")
              ->GetComponent(0, 0),
    0.0);
  const auto expectLandmarksOnPartners =
    [](vtkPolyData* output, const std::string& prefix, vtkPolyData* from, vtkPolyData* to,
      const std::vector<vtkIdType>& fromVertex, const std::vector<vtkIdType>& toVertex)
  {
    expectInputMesh(output, from);
    const densecorr::Points images = expectImagesOnTheOtherMesh(output, prefix, to);
    for (std::size_t l = 0; l < fromVertex.size(); ++l)
    {
      EXPECT_LT((images.row(fromVertex[l]) - Eigen::RowVector3d(to->GetPoint(toVertex[l]))).norm(),
        1e-6 * to->GetLength())
        << prefix << ": landmark " << l << " at vertex " << fromVertex[l];
    }
  };
  expectLandmarksOnPartners(extractor->GetSourceOutput(), "Target", pair.sourceMesh,
    pair.targetMesh, pair.sourceVertex, pair.targetVertex);
  expectLandmarksOnPartners(extractor->GetTargetOutput(), "Source", pair.targetMesh,
    pair.sourceMesh, pair.targetVertex, pair.sourceVertex);
}
