// SPDX-License-Identifier: GPL-3.0-or-later
// A flattening aborted by its progress observer (as ParaView's abort and
// scripts do: AbortExecuteOn()) stops at once, leaves empty outputs and says
// it was cancelled; the next update flattens normally.
#include "SyntheticMeshes.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
using Clock = std::chrono::steady_clock;

/// A bumpy square of cells x cells squares (2 cells^2 triangles): one disk
/// that ABF++ needs several Newton iterations for.
vtkSmartPointer<vtkPolyData> bumpySquare(int cells)
{
  densecorr::TriangleMesh mesh = densecorr::testing::grid(cells, cells, 1.0 / cells);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const double x = mesh.points(v, 0);
    const double y = mesh.points(v, 1);
    mesh.points(v, 2) = 0.25 * std::sin(3.0 * x) * std::cos(4.0 * y) + 0.1 * x * y;
  }
  return densecorr::vtk::toPolyData(mesh);
}

struct Watch
{
  vtkDCABFFlattener* filter = nullptr;
  double abortAt = 2.0;
  bool requested = false;
  Clock::time_point requestTime;
  int eventsAfter = 0;
  double largestAfter = 0.0;
  int errors = 0;

  static void OnProgress(vtkObject*, unsigned long, void* self, void* data)
  {
    auto* watch = static_cast<Watch*>(self);
    const double progress = *static_cast<double*>(data);
    if (watch->requested)
    {
      ++watch->eventsAfter;
      watch->largestAfter = std::max(watch->largestAfter, progress);
    }
    else if (progress >= watch->abortAt)
    {
      watch->requested = true;
      watch->requestTime = Clock::now();
      watch->filter->AbortExecuteOn();
    }
  }
  static void OnError(vtkObject*, unsigned long, void* self, void*)
  {
    ++static_cast<Watch*>(self)->errors;
  }
};
} // namespace

TEST(vtkDCABFFlattener, AnAbortFromAProgressObserverStopsTheFlatteningAtOnce)
{
  // DENSECORR_CANCEL_CELLS=224 makes the 100k-triangle case (for a latency
  // measurement by hand); the default keeps the test quick.
  const char* cellsVariable = std::getenv("DENSECORR_CANCEL_CELLS");
  const int cells = cellsVariable ? std::atoi(cellsVariable) : 60;
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputData(bumpySquare(cells));
  Watch watch;
  watch.filter = flattener;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&watch);
  progress->SetCallback(&Watch::OnProgress);
  flattener->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<vtkCallbackCommand> error;
  error->SetClientData(&watch);
  error->SetCallback(&Watch::OnError);
  flattener->AddObserver(vtkCommand::ErrorEvent, error);
  flattener->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, error);

  // Once through, to know how long the whole flattening takes.
  auto start = Clock::now();
  flattener->Update();
  const double whole = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_STREQ(flattener->GetLastError(), "");
  const vtkIdType points = flattener->GetOutput()->GetNumberOfPoints();
  ASSERT_GT(points, 0);
  double first[3];
  flattener->GetOutput()->GetPoint(points / 2, first);

  // Aborted during the Newton iterations.
  watch.abortAt = 0.3;
  flattener->Modified();
  flattener->Update();
  ASSERT_TRUE(watch.requested);
  const double latency = std::chrono::duration<double>(Clock::now() - watch.requestTime).count();
  std::cout << 2 * cells * cells << " triangles: the whole flattening took " << whole
            << " s; from the abort request to the end of Update " << latency << " s\n";
  EXPECT_TRUE(flattener->GetLastUpdateCancelled());
  EXPECT_NE(std::string(flattener->GetLastError()).find("cancelled"), std::string::npos)
    << flattener->GetLastError();
  EXPECT_EQ(flattener->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(flattener->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(watch.errors, 0) << "a cancel is not an error";
  // Nothing ran on after the request: the flattening stopped at its next
  // progress report, and only the executive's own end event (1.0) followed.
  std::cout << watch.eventsAfter << " progress events after the request\n";
  EXPECT_LE(watch.eventsAfter, 1);

  // Run again, it flattens as before: the cancel left nothing behind.
  watch.abortAt = 2.0;
  watch.requested = false;
  flattener->Modified();
  flattener->Update();
  EXPECT_STREQ(flattener->GetLastError(), "");
  EXPECT_FALSE(flattener->GetLastUpdateCancelled());
  ASSERT_EQ(flattener->GetOutput()->GetNumberOfPoints(), points);
  double again[3];
  flattener->GetOutput()->GetPoint(points / 2, again);
  EXPECT_NEAR(again[0], first[0], 1e-9);
  EXPECT_NEAR(again[1], first[1], 1e-9);
}
