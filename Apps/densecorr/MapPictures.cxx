// SPDX-License-Identifier: GPL-3.0-or-later
#include "MapPictures.h"

#include "Pictures.h"

#include "vtkDCDenseCorrespondence.h"
#include "vtkDCSchema.h"

#include "densecorr/Mesh.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace densecorr::app
{

namespace
{
const double partPalette[][3] = {{0.90, 0.62, 0.35}, {0.45, 0.68, 0.85}, {0.60, 0.80, 0.50},
  {0.85, 0.55, 0.70}, {0.75, 0.75, 0.45}, {0.55, 0.55, 0.80}};

vtkSmartPointer<vtkRenderer> viewport(double x0, double x1)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(x0, 0.0, x1, 1.0);
  renderer->SetBackground(1.0, 1.0, 1.0);
  return renderer;
}

void addMesh(vtkRenderer* renderer, vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  // Point colours where a copy has them, else cell colours (parts, paths).
  mapper->SetScalarModeToDefault();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
}

/// A copy of `mesh` with RGB point colours from `colour(point id)`.
template <typename Colour>
vtkSmartPointer<vtkPolyData> coloured(vtkPolyData* mesh, Colour colour)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->CopyStructure(mesh);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("Colour");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const Eigen::Vector3d c = colour(i).cwiseMax(0.0).cwiseMin(1.0);
    for (int k = 0; k < 3; ++k)
    {
      rgb->SetTypedComponent(i, k, static_cast<unsigned char>(255.0 * c[k]));
    }
  }
  copy->GetPointData()->SetScalars(rgb);
  return copy;
}

Eigen::Vector3d point(vtkPolyData* mesh, vtkIdType i)
{
  double x[3];
  mesh->GetPoint(i, x);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

Eigen::Vector3d mappedPoint(vtkPolyData* mesh, const char* array, vtkIdType i)
{
  vtkDataArray* images = mesh->GetPointData()->GetArray(array);
  return Eigen::Vector3d(
    images->GetComponent(i, 0), images->GetComponent(i, 1), images->GetComponent(i, 2));
}

/// Colours given by position in the source's bounding box: neighbouring
/// points look alike, so a good map carries smooth colours to smooth colours.
struct PositionColour
{
  explicit PositionColour(vtkPolyData* source)
  {
    double bounds[6];
    source->GetBounds(bounds);
    low = Eigen::Vector3d(bounds[0], bounds[2], bounds[4]);
    span = Eigen::Vector3d(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
             .cwiseMax(1e-12);
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const
  {
    return (x - low).cwiseQuotient(span);
  }
  Eigen::Vector3d low, span;
};

/// A 3-D checkerboard of squares a tenth of the source's size.
struct Checkerboard
{
  explicit Checkerboard(vtkPolyData* source)
    : size(source->GetLength() / 12.0)
  {
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const
  {
    const long parity =
      std::lround(std::floor(x.x() / size) + std::floor(x.y() / size) + std::floor(x.z() / size));
    return parity % 2 == 0 ? Eigen::Vector3d(0.95, 0.95, 0.95) : Eigen::Vector3d(0.15, 0.25, 0.55);
  }
  double size;
};

/// Per point of `mesh`, the log of the map's area scale round it: the area
/// of its triangles' images (point array `images`) over their own, relative
/// to that ratio over the whole mesh, so that a map that keeps proportions
/// gives 0 everywhere whatever the two meshes' sizes. Area-weighted over the
/// point's triangles.
Eigen::VectorXd logAreaScale(vtkPolyData* mesh, const char* images)
{
  vtkDataArray* image = mesh->GetPointData()->GetArray(images);
  const auto at = [](vtkDataArray* coordinates, vtkIdType i)
  {
    return Eigen::Vector3d(coordinates->GetComponent(i, 0), coordinates->GetComponent(i, 1),
      coordinates->GetComponent(i, 2));
  };
  const auto area = [&](vtkDataArray* coordinates, const vtkIdType* ids)
  {
    return 0.5 *
      (at(coordinates, ids[1]) - at(coordinates, ids[0]))
        .cross(at(coordinates, ids[2]) - at(coordinates, ids[0]))
        .norm();
  };
  vtkDataArray* own = mesh->GetPoints()->GetData();
  std::vector<std::array<vtkIdType, 3>> corners(mesh->GetNumberOfCells());
  Eigen::VectorXd ownArea(corners.size()), imageArea(corners.size());
  for (vtkIdType f = 0; f < mesh->GetNumberOfCells(); ++f)
  {
    const vtkIdType* ids;
    vtkIdType count;
    mesh->GetCellPoints(f, count, ids);
    std::copy(ids, ids + 3, corners[f].begin());
    ownArea[f] = area(own, ids);
    imageArea[f] = area(image, ids);
  }
  const double overall = std::log(imageArea.sum() / ownArea.sum());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mesh->GetNumberOfPoints());
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(mesh->GetNumberOfPoints());
  for (std::size_t f = 0; f < corners.size(); ++f)
  {
    if (ownArea[f] > 0.0 && imageArea[f] > 0.0)
    {
      for (const vtkIdType v : corners[f])
      {
        sum[v] += ownArea[f] * (std::log(imageArea[f] / ownArea[f]) - overall);
        weight[v] += ownArea[f];
      }
    }
  }
  return sum.cwiseQuotient(weight.cwiseMax(1e-300));
}

/// Blue where the map shrinks (-range and below), white where it keeps
/// area, red where it grows (range and above).
Eigen::Vector3d divergingColour(double value, double range)
{
  const double t = std::clamp(value / range, -1.0, 1.0);
  const Eigen::Vector3d white(0.97, 0.97, 0.97);
  const Eigen::Vector3d end =
    t < 0.0 ? Eigen::Vector3d(0.15, 0.3, 0.8) : Eigen::Vector3d(0.8, 0.15, 0.1);
  return white + std::abs(t) * (end - white);
}

/// The 95th percentile of |values|, at least `floor`.
double colourRange(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor)
{
  std::vector<double> magnitudes;
  for (const Eigen::VectorXd* values : {&a, &b})
  {
    for (Eigen::Index i = 0; i < values->size(); ++i)
    {
      magnitudes.push_back(std::abs((*values)[i]));
    }
  }
  const auto rank = magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() * 95 / 100);
  std::nth_element(magnitudes.begin(), rank, magnitudes.end());
  return std::max(floor, rank == magnitudes.end() ? 0.0 : *rank);
}

void addCaption(vtkRenderer* renderer, const std::string& caption)
{
  vtkNew<vtkTextActor> text;
  text->SetInput(caption.c_str());
  text->GetTextProperty()->SetFontSize(18);
  text->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  text->SetDisplayPosition(12, 12);
  renderer->AddActor2D(text);
}

/// Renders source and target side by side, each from the same direction,
/// with `caption` under the source.
void sideBySide(vtkPolyData* source, vtkPolyData* target, const std::filesystem::path& file,
  const std::vector<vtkSmartPointer<vtkPolyData>>& sourceExtras = {},
  const std::vector<vtkSmartPointer<vtkPolyData>>& targetExtras = {},
  const std::string& caption = "")
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1400, 600);
  auto left = viewport(0.0, 0.5);
  auto right = viewport(0.5, 1.0);
  addMesh(left, source);
  addMesh(right, target);
  for (const auto& extra : sourceExtras)
  {
    addMesh(left, extra);
  }
  for (const auto& extra : targetExtras)
  {
    addMesh(right, extra);
  }
  if (!caption.empty())
  {
    addCaption(left, caption);
  }
  for (vtkRenderer* renderer : {left.Get(), right.Get()})
  {
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Azimuth(30.0);
    renderer->GetActiveCamera()->Elevation(15.0);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.25);
    window->AddRenderer(renderer);
  }
  writeWindowPNG(window, file.string());
}

vtkSmartPointer<vtkPolyData> partColoured(vtkPolyData* segmented)
{
  vtkDataArray* parts = segmented->GetCellData()->GetArray(densecorr::vtk::schema::PartId);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->CopyStructure(segmented);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(segmented->GetNumberOfCells());
  for (vtkIdType f = 0; f < segmented->GetNumberOfCells(); ++f)
  {
    const auto* c = partPalette[static_cast<int>(parts->GetComponent(f, 0)) % 6];
    for (int k = 0; k < 3; ++k)
    {
      rgb->SetTypedComponent(f, k, static_cast<unsigned char>(255.0 * c[k]));
    }
  }
  copy->GetCellData()->SetScalars(rgb);
  return copy;
}

/// The paths as tubes: closed paths dark grey, open paths (slits, the
/// landmark file's and the automatic ones) magenta, apart from the parts'
/// pastel colours.
vtkSmartPointer<vtkPolyData> tubes(vtkPolyData* paths, double radius)
{
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(paths);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(8);
  tube->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->CopyStructure(tube->GetOutput());
  vtkDataArray* open = tube->GetOutput()->GetCellData()->GetArray(densecorr::vtk::schema::OpenPath);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(result->GetNumberOfCells());
  for (vtkIdType c = 0; c < result->GetNumberOfCells(); ++c)
  {
    const bool slit = open && open->GetComponent(c, 0) >= 0;
    const unsigned char colour[3] = {static_cast<unsigned char>(slit ? 190 : 60),
      static_cast<unsigned char>(slit ? 0 : 60), static_cast<unsigned char>(slit ? 190 : 60)};
    for (int k = 0; k < 3; ++k)
    {
      rgb->SetTypedComponent(c, k, colour[k]);
    }
  }
  result->GetCellData()->SetScalars(rgb);
  return result;
}

std::vector<vtkSmartPointer<vtkPolyData>> landmarkBalls(vtkPolyData* segmented, double radius)
{
  std::vector<vtkSmartPointer<vtkPolyData>> balls;
  vtkDataArray* landmarks = segmented->GetPointData()->GetArray(densecorr::vtk::schema::LandmarkId);
  std::vector<bool> drawn(1024, false);
  for (vtkIdType i = 0; i < segmented->GetNumberOfPoints(); ++i)
  {
    const int l = static_cast<int>(landmarks->GetComponent(i, 0));
    if (l < 0 || (l < 1024 && drawn[l]))
    {
      continue;
    }
    if (l < 1024)
    {
      drawn[l] = true;
    }
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(segmented->GetPoint(i));
    ball->SetRadius(radius);
    ball->Update();
    balls.push_back(
      coloured(ball->GetOutput(), [](vtkIdType) { return Eigen::Vector3d(0.8, 0.1, 0.1); }));
  }
  return balls;
}

/// The aligned flattenings of each pair drawn over each other: source in
/// red, target in blue, one pair beside the next.
void overlaidFlattenings(
  vtkPolyData* source, vtkPolyData* target, const std::filesystem::path& file)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1400, 700);
  auto renderer = viewport(0.0, 1.0);
  for (const auto& [mesh, colour] : {std::make_pair(source, Eigen::Vector3d(0.85, 0.2, 0.2)),
         std::make_pair(target, Eigen::Vector3d(0.2, 0.3, 0.85))})
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetRepresentationToWireframe();
    actor->GetProperty()->SetColor(colour.x(), colour.y(), colour.z());
    actor->GetProperty()->SetOpacity(0.6);
    renderer->AddActor(actor);
  }
  renderer->ResetCamera();
  window->AddRenderer(renderer);
  writeWindowPNG(window, file.string());
}
/// The map's area distortion on both meshes (each through its own map), on
/// one colour scale.
void distortionPicture(vtkPolyData* source, vtkPolyData* target, const std::filesystem::path& file)
{
  const Eigen::VectorXd forward = logAreaScale(source, "TargetPoint");
  const Eigen::VectorXd backward = logAreaScale(target, "SourcePoint");
  const double range = colourRange(forward, backward, 0.05);
  std::ostringstream caption;
  caption << std::fixed << std::setprecision(2)
          << "the map's area scale, relative: blue <= " << std::exp(-range)
          << ", red >= " << std::exp(range);
  sideBySide(coloured(source, [&](vtkIdType i) { return divergingColour(forward[i], range); }),
    coloured(target, [&](vtkIdType i) { return divergingColour(backward[i], range); }), file, {},
    {}, caption.str());
}
} // namespace

nlohmann::json drawPictures(vtkDCDenseCorrespondence* job, const std::filesystem::path& directory)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw Error("--pictures needs a display to render with; on a headless machine run the command "
                "under 'xvfb-run -a'");
  }
  vtkPolyData* source = job->GetSourceOutput();
  vtkPolyData* target = job->GetTargetOutput();
  const double radius = 0.006 * source->GetLength();

  vtkPolyData* segmentedSource = job->GetSegmentedSource();
  vtkPolyData* segmentedTarget = job->GetSegmentedTarget();
  auto sourceExtras = landmarkBalls(segmentedSource, 2 * radius);
  sourceExtras.push_back(tubes(job->GetSourcePaths(), radius));
  auto targetExtras =
    landmarkBalls(segmentedTarget, 2 * radius * target->GetLength() / source->GetLength());
  targetExtras.push_back(
    tubes(job->GetTargetPaths(), radius * target->GetLength() / source->GetLength()));
  sideBySide(partColoured(segmentedSource), partColoured(segmentedTarget), directory / "parts.png",
    sourceExtras, targetExtras, "closed paths grey, open paths (slits) magenta");

  const Checkerboard checker(source);
  sideBySide(coloured(source, [&](vtkIdType i) { return checker(point(source, i)); }),
    coloured(target, [&](vtkIdType i) { return checker(mappedPoint(target, "SourcePoint", i)); }),
    directory / "checkerboard.png");

  const PositionColour colour(source);
  sideBySide(coloured(source, [&](vtkIdType i) { return colour(point(source, i)); }),
    coloured(target, [&](vtkIdType i) { return colour(mappedPoint(target, "SourcePoint", i)); }),
    directory / "colours.png");

  overlaidFlattenings(
    job->GetAlignedSource(), job->GetAlignedTarget(), directory / "flattened.png");
  distortionPicture(source, target, directory / "distortion.png");
  return nlohmann::json::array(
    {"parts.png", "checkerboard.png", "colours.png", "flattened.png", "distortion.png"});
}

} // namespace densecorr::app
