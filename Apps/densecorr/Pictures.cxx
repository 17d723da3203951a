// SPDX-License-Identifier: GPL-3.0-or-later
#include "Pictures.h"

#include "densecorr/FileWriting.h"
#include "densecorr/Mesh.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace densecorr::app
{

namespace
{
constexpr int width = 800;
constexpr int height = 600;

void addText(vtkRenderer* renderer, const std::string& text, double x, double y, int size,
  int justification = VTK_TEXT_LEFT)
{
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->SetPosition(x, y);
  actor->GetTextProperty()->SetFontSize(size);
  actor->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  actor->GetTextProperty()->SetJustification(justification);
  renderer->AddActor2D(actor);
}

std::string number(double value)
{
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

void render(vtkRenderer* renderer, const std::string& fileName)
{
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  writeWindowPNG(window, fileName);
}

/// A 2-D polyline in normalized viewport coordinates; blue for the data
/// (grey 0), grey for the axes.
void addPolyline(
  vtkRenderer* renderer, const Eigen::MatrixX2d& points, double grey, float lineWidth)
{
  vtkNew<vtkPoints> coordinates;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<int>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    line->InsertCellPoint(coordinates->InsertNextPoint(points(i, 0), points(i, 1), 0.0));
  }
  vtkNew<vtkPolyData> polyline;
  polyline->SetPoints(coordinates);
  polyline->SetLines(line);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(polyline);
  mapper->SetTransformCoordinate(normalized);
  vtkNew<vtkActor2D> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(grey, grey, grey == 0.0 ? 0.8 : grey);
  actor->GetProperty()->SetLineWidth(lineWidth);
  renderer->AddActor2D(actor);
}
} // namespace

void requireDisplay()
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw Error("--pictures renders with VTK, which needs an X display here: run the command "
                "under `xvfb-run -a`, or leave out --pictures");
  }
}

void writeWindowPNG(vtkRenderWindow* window, const std::string& fileName)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(window);
  image->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputConnection(image->GetOutputPort());
  writer->Write();
  vtkUnsignedCharArray* encoded = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !encoded)
  {
    throw Error(fileName + ": the picture could not be encoded");
  }
  writeWholeFile(fileName,
    std::string(reinterpret_cast<const char*>(encoded->GetPointer(0)),
      static_cast<std::size_t>(encoded->GetNumberOfValues())),
    fileName);
}

void writePlot(const std::string& fileName, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
  const std::string& title, const std::string& xLabel, const std::string& yLabel)
{
  constexpr double left = 0.12, right = 0.95, bottom = 0.12, top = 0.88;
  vtkNew<vtkRenderer> renderer;
  const double x0 = x.size() ? x.minCoeff() : 0.0;
  const double x1 = x.size() && x.maxCoeff() > x0 ? x.maxCoeff() : x0 + 1.0;
  const double y1 = y.size() && y.maxCoeff() > 0.0 ? y.maxCoeff() : 1.0;
  Eigen::MatrixX2d curve(x.size(), 2);
  curve.col(0) = left + (right - left) * (x.array() - x0) / (x1 - x0);
  curve.col(1) = bottom + (top - bottom) * y.array() / y1;
  Eigen::MatrixX2d axes(3, 2);
  axes << left, top, left, bottom, right, bottom;
  addPolyline(renderer, axes, 0.3, 1.5f);
  if (curve.rows() > 1)
  {
    addPolyline(renderer, curve, 0.0, 2.0f);
  }
  addText(renderer, title, 0.5, 0.93, 20, VTK_TEXT_CENTERED);
  addText(renderer, xLabel, 0.5, 0.03, 16, VTK_TEXT_CENTERED);
  addText(renderer, yLabel, 0.01, 0.5, 16);
  addText(renderer, number(x0), left, bottom - 0.05, 14, VTK_TEXT_CENTERED);
  addText(renderer, number(x1), right, bottom - 0.05, 14, VTK_TEXT_CENTERED);
  addText(renderer, "0", left - 0.01, bottom, 14, VTK_TEXT_RIGHT);
  addText(renderer, number(y1), left - 0.01, top - 0.02, 14, VTK_TEXT_RIGHT);
  render(renderer, fileName);
}

void writeMeshPicture(const std::string& fileName, vtkPolyData* mesh, const std::string& array,
  const std::string& title)
{
  vtkDataArray* values = mesh->GetPointData()->GetArray(array.c_str());
  if (!values)
  {
    throw Error(fileName + ": the mesh has no point array '" + array + "' to colour by");
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(array.c_str());
  mapper->ScalarVisibilityOn();
  if (vtkUnsignedCharArray::SafeDownCast(values) && values->GetNumberOfComponents() == 3)
  {
    mapper->SetColorModeToDirectScalars();
  }
  else
  {
    vtkNew<vtkLookupTable> colours;
    colours->SetHueRange(0.667, 0.0);
    colours->SetNanColor(0.8, 0.8, 0.8, 1.0);
    colours->Build();
    mapper->SetLookupTable(colours);
    mapper->SetScalarRange(values->GetRange(0));
    mapper->UseLookupTableScalarRangeOff();
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(mapper->GetLookupTable());
    bar->SetTitle(array.c_str());
    bar->GetTitleTextProperty()->SetColor(0.0, 0.0, 0.0);
    bar->GetLabelTextProperty()->SetColor(0.0, 0.0, 0.0);
    bar->SetWidth(0.1);
    renderer->AddActor2D(bar);
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  addText(renderer, title, 0.5, 0.94, 18, VTK_TEXT_CENTERED);
  renderer->ResetCamera();
  render(renderer, fileName);
}

void writeMeshGrid(const std::string& fileName,
  const std::vector<std::vector<vtkPolyData*>>& meshes,
  const std::vector<std::vector<std::string>>& labels)
{
  constexpr int cell = 300;
  const int rows = static_cast<int>(meshes.size());
  const int columns = rows ? static_cast<int>(meshes.front().size()) : 0;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(columns * cell, rows * cell);
  vtkCamera* shared = nullptr;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(1.0, 1.0, 1.0);
      renderer->SetViewport(static_cast<double>(c) / columns,
        1.0 - static_cast<double>(r + 1) / rows, static_cast<double>(c + 1) / columns,
        1.0 - static_cast<double>(r) / rows);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(meshes[r][c]);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.85, 0.8, 0.7);
      renderer->AddActor(actor);
      addText(renderer, labels[r][c], 0.5, 0.9, 14, VTK_TEXT_CENTERED);
      if (!shared)
      {
        // From above the side, so that a change of height or of width shows.
        renderer->GetActiveCamera()->Elevation(60.0);
        renderer->GetActiveCamera()->OrthogonalizeViewUp();
        renderer->ResetCamera();
        shared = renderer->GetActiveCamera();
      }
      renderer->SetActiveCamera(shared);
      window->AddRenderer(renderer);
      renderers.push_back(renderer);
    }
  }
  for (vtkRenderer* renderer : renderers)
  {
    // Each its own mesh's depth: the shared camera was fitted to the first.
    renderer->ResetCameraClippingRange();
  }
  writeWindowPNG(window, fileName);
}

} // namespace densecorr::app
