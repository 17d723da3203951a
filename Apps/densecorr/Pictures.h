// SPDX-License-Identifier: GPL-3.0-or-later
// PNG pictures rendered offscreen with VTK: error plots and coloured meshes.
// Rendering needs an X display on Debian's VTK; headless, run the command
// under `xvfb-run -a`.
#ifndef densecorr_app_Pictures_h
#define densecorr_app_Pictures_h

#include <Eigen/Core>

#include <string>
#include <vector>

class vtkPolyData;
class vtkRenderWindow;

namespace densecorr::app
{

/// Throws densecorr::Error saying how to get one when there is no display.
void requireDisplay();

/// Renders `window` and writes what it shows as a PNG file, encoded in
/// memory and written checked (a full disk is an error, not a short file).
void writeWindowPNG(vtkRenderWindow* window, const std::string& fileName);

/// A line plot of y over x (increasing x), with the ranges on the axes.
void writePlot(const std::string& fileName, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
  const std::string& title, const std::string& xLabel, const std::string& yLabel);

/// The mesh coloured by point array `array`: a 3-component unsigned char
/// array as RGB, any other through a blue-to-red map with a scalar bar.
void writeMeshPicture(const std::string& fileName, vtkPolyData* mesh, const std::string& array,
  const std::string& title);

/// Meshes in a grid of viewports, `meshes[row][column]`, each labelled, all
/// seen from one camera (the first mesh's fit) so that sizes compare.
void writeMeshGrid(const std::string& fileName,
  const std::vector<std::vector<vtkPolyData*>>& meshes,
  const std::vector<std::vector<std::string>>& labels);

} // namespace densecorr::app

#endif
