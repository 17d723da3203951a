// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDCMeshReader on files that are not what their names say, damaged or
// hostile: every one fails fast with an error naming the file, none crashes.
#include "../../Core/Common/MeshFileWriting.h"
#include "DenseCorrTestData.h"
#include "vtkDCMeshReader.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

namespace
{
using densecorr::testing::outputPath;
using densecorr::testing::writeFile;

/// The error reading `file` gives, "" if it reads; VTK's console output,
/// which must stay empty, goes to `console`.
std::string readError(const std::string& file, bool validate = true, std::string* console = nullptr)
{
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkNew<vtkStringOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  vtkNew<vtkDCMeshReader> reader;
  // What a caller does who reports LastError itself: silence the filter and
  // its own executive; whatever VTK prints then came from inside the reader.
  vtkNew<vtkCallbackCommand> silent;
  reader->AddObserver(vtkCommand::ErrorEvent, silent);
  reader->AddObserver(vtkCommand::WarningEvent, silent);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silent);
  reader->SetFileName(file.c_str());
  reader->SetValidate(validate);
  reader->Update();
  vtkOutputWindow::SetInstance(previous);
  if (console)
  {
    *console = window->GetOutput();
  }
  return reader->GetLastError();
}

const char* const legacySquare = "# vtk DataFile Version 3.0\nsquare\nASCII\nDATASET POLYDATA\n"
                                 "POINTS 4 float\n0 0 0 1 0 0 1 1 0 0 1 0\n"
                                 "POLYGONS 1 5\n4 0 1 2 3\n";
} // namespace

TEST(vtkDCMeshReaderHostileInput, DirectoriesAndEmptyFilesSayWhatTheyAre)
{
  const std::string directory = outputPath("a_directory.ply");
  std::filesystem::create_directories(directory);
  EXPECT_EQ(readError(directory), directory + ": is a directory, not a mesh file");
  for (const std::string name :
    {"empty.ply", "empty.stl", "empty.obj", "empty.off", "empty.vtk", "empty.vtp"})
  {
    const std::string file = outputPath(name);
    writeFile(file, "");
    EXPECT_EQ(readError(file), file + ": is empty");
  }
  EXPECT_EQ(readError(outputPath("missing.ply")), outputPath("missing.ply") + ": no such file");
}

TEST(vtkDCMeshReaderHostileInput, EveryFormatReadsTheSameMeshInTheContractsOrder)
{
  const auto bull = densecorr::testing::withFullPrecision(densecorr::testing::cgalMesh("bull"));
  struct Case
  {
    std::string name;
    std::string text;
  };
  const Case cases[] = {{"bull_rt.off", densecorr::testing::writeOFF(bull)},
    {"bull_rt_ascii.ply", densecorr::testing::writePLY(bull, densecorr::testing::PLYFormat::Ascii)},
    {"bull_rt_be.ply",
      densecorr::testing::writePLY(bull, densecorr::testing::PLYFormat::BinaryBigEndian)},
    {"bull_rt.obj", densecorr::testing::writeOBJ(bull, true)},
    {"bull_rt.stl", densecorr::testing::writeAsciiSTL(bull)}};
  for (const Case& c : cases)
  {
    const std::string file = outputPath(c.name);
    writeFile(file, c.text);
    const auto read = densecorr::vtk::toTriangleMesh(densecorr::vtk::readMesh(file), c.name);
    const auto expected =
      c.name == "bull_rt.stl" ? densecorr::testing::asFirstAppearance(bull) : bull;
    EXPECT_EQ(read.points, expected.points) << c.name;
    EXPECT_EQ(read.triangles, expected.triangles) << c.name;
  }
}

TEST(vtkDCMeshReaderHostileInput, LegacyHeadersWithHugeCountsFailAtOnce)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string points = outputPath("huge_points.vtk");
  writeFile(points,
    "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n"
    "POINTS 2000000000 double\n0000\n");
  std::string message = readError(points);
  EXPECT_EQ(message,
    points +
      ":5: damaged legacy VTK file: 'POINTS 2000000000 double' promises "
      "more than the 83 bytes of the file can hold");
  const std::string polygons = outputPath("huge_polygons.vtk");
  writeFile(polygons,
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
    "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4000000000\n3 0 1 2\n");
  message = readError(polygons);
  EXPECT_EQ(message.rfind(polygons + ":7: damaged legacy VTK file: 'POLYGONS 1 4000000000'", 0), 0u)
    << message;
  const std::string field = outputPath("huge_field.vtk");
  writeFile(field,
    std::string(legacySquare) + "POINT_DATA 4\nFIELD data 1\nweights 1000000 4 float\n0 0 0 0\n");
  message = readError(field);
  EXPECT_EQ(message.rfind(field + ":11: damaged legacy VTK file: 'weights 1000000 4 float'", 0), 0u)
    << message;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(vtkDCMeshReaderHostileInput, LegacyCellCountsAreCheckedBeforeVTKReadsThem)
{
  // VTK trusts each cell's point count: a damaged one (found by fuzzing) made
  // it read far past the section, a SIGSEGV.
  const std::string header = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  const std::string ascii = outputPath("bad_cell.vtk");
  writeFile(ascii, header + "POLYGONS 2 8\n3 0 1 2\n9 0 1 2\n");
  EXPECT_EQ(readError(ascii),
    ascii +
      ":7: damaged legacy VTK file: 'POLYGONS 2 8' has a damaged cell 1 (a point count of 9 "
      "where 3 entries are left)");
  std::string binary = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n"
                       "POINTS 3 float\n" +
    std::string(36, '\0') + "\nPOLYGONS 1 4\n";
  for (const unsigned char count : {3, 0x30})
  {
    std::string cells =
      binary + std::string(3, '\0') + static_cast<char>(count) + std::string(12, '\0') + "\n";
    const std::string file = outputPath("bad_binary_cell.vtk");
    writeFile(file, cells);
    const std::string message = readError(file);
    if (count == 3)
    {
      EXPECT_EQ(message.find("damaged"), std::string::npos) << message;
    }
    else
    {
      EXPECT_EQ(message,
        file +
          ":7: damaged legacy VTK file: 'POLYGONS 1 4' has a damaged cell 0 (a point count of "
          "48 where 3 entries are left)");
    }
  }
  const std::string offsets = outputPath("bad_offsets.vtk");
  writeFile(offsets,
    "# vtk DataFile Version 5.1\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 5\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  EXPECT_EQ(readError(offsets),
    offsets +
      ":7: damaged legacy VTK file: 'POLYGONS 2 3' has offsets that end at 5, not at the 3 "
      "connectivity entries it declares");
}

TEST(vtkDCMeshReaderHostileInput, LegacyMetadataIsReadAsVTKReadsIt)
{
  // VTK 9 writes METADATA blocks after arrays; one read otherwise than VTK
  // reads it left VTK elsewhere in the file (a SIGSEGV found by fuzzing).
  const std::string points = "# vtk DataFile Version 5.1\nx\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  const std::string cells = "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\n"
                            "CONNECTIVITY vtktypeint64\n0 1 2\n";
  const std::string good = outputPath("metadata.vtk");
  writeFile(good,
    points + "METADATA\nINFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1\n\n" +
      cells + "POINT_DATA 3\nSCALARS height float 1\nLOOKUP_TABLE default\n0 1 2\n" +
      "METADATA\nCOMPONENT_NAMES\nh\n\n");
  EXPECT_EQ(readError(good), "");
  const std::string bad = outputPath("bad_metadata.vtk");
  writeFile(bad, points + "METADATA 4 16\n\n" + cells);
  EXPECT_EQ(readError(bad),
    bad + ":5: damaged legacy VTK file: 'POINTS 3 float' has more after METADATA on its line");
}

TEST(vtkDCMeshReaderHostileInput, LegacyFilesOfOtherDatasetsOrOutOfRangeIdsAreRejected)
{
  const std::string grid = outputPath("grid.vtk");
  writeFile(grid,
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
    "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n");
  EXPECT_EQ(readError(grid),
    grid + ": holds a legacy VTK DATASET UNSTRUCTURED_GRID; densecorr reads only POLYDATA meshes");
  const std::string text = outputPath("text.vtk");
  writeFile(text, "solid not a vtk file\n");
  EXPECT_EQ(readError(text),
    text + ": not a legacy VTK file (its first line is not '# vtk DataFile Version ...')");
  // An index beyond the points: VTK reads it as it is; it must never be used.
  const std::string ids = outputPath("bad_ids.vtk");
  std::string square = legacySquare;
  square.replace(square.find("4 0 1 2 3"), 9, "4 0 1 2 7");
  writeFile(ids, square);
  for (const bool validate : {true, false})
  {
    EXPECT_EQ(readError(ids, validate), ids + ": face 1 refers to vertex 7 of 4") << validate;
  }
  // A NaN in binary data (VTK's ascii parser would reject the token itself).
  const std::string nan = outputPath("nan.vtk");
  std::string binary = "# vtk DataFile Version 3.0\nsquare\nBINARY\nDATASET POLYDATA\n"
                       "POINTS 4 float\n";
  const float coordinates[12] = {0, 0, 0, 1, 0, 0, 1, std::nanf(""), 0, 0, 1, 0};
  for (float value : coordinates)
  {
    densecorr::testing::appendBinary<float>(binary, value, true);
  }
  binary += "\nPOLYGONS 1 5\n";
  for (int value : {4, 0, 1, 2, 3})
  {
    densecorr::testing::appendBinary<std::int32_t>(binary, value, true);
  }
  binary += "\n";
  writeFile(nan, binary);
  EXPECT_EQ(readError(nan, false), nan + ": vertex 2 has a non-finite coordinate (nan)");
  // And a good one still reads: the quad is fanned.
  const std::string good = outputPath("square.vtk");
  writeFile(good, legacySquare);
  EXPECT_EQ(readError(good), "");
}

TEST(vtkDCMeshReaderHostileInput, XMLFilesWithHugeCountsFailAtOnce)
{
  const std::string file = outputPath("huge.vtp");
  writeFile(file,
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n"
    "<PolyData><Piece NumberOfPoints=\"3000000000\" NumberOfPolys=\"1\">\n"
    "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
    "format=\"ascii\">0 0 0</DataArray></Points>\n"
    "</Piece></PolyData></VTKFile>\n");
  const std::string message = readError(file);
  EXPECT_EQ(message.rfind(file + ": damaged VTK XML file: NumberOfPoints=\"...\" promises", 0), 0u)
    << message;
  const std::string grid = outputPath("grid.vtp");
  writeFile(grid, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n</VTKFile>\n");
  EXPECT_EQ(readError(grid),
    grid + ": holds VTK XML type 'UnstructuredGrid'; densecorr reads only PolyData (.vtp) meshes");
}

TEST(vtkDCMeshReaderHostileInput, VTKsOwnMessagesGoIntoTheErrorNotTheConsole)
{
  // A value VTK cannot read as a float (densecorr's own walk of the file
  // takes it as a number, and stops short files before VTK sees them).
  const std::string legacy = outputPath("overflowing_points.vtk");
  writeFile(legacy,
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
    "POINTS 3 float\n0 0 0 1 0 1e999 0 1 0\n");
  std::string console;
  std::string message = readError(legacy, true, &console);
  EXPECT_EQ(message.rfind(legacy + ": could not be read (", 0), 0u) << message;
  EXPECT_NE(message.find("Error reading ascii data"), std::string::npos) << message;
  EXPECT_EQ(console, "");
  const std::string shortPoints = outputPath("short_points.vtk");
  writeFile(shortPoints,
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
    "POINTS 3 float\n0 0 0 1 0\n");
  EXPECT_EQ(readError(shortPoints, true, &console),
    shortPoints + ":5: damaged legacy VTK file: 'POINTS 3 float' ends inside its data");
  EXPECT_EQ(console, "");
  const std::string xml = outputPath("broken.vtp");
  writeFile(xml,
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n"
    "<PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n<Points><<<\n");
  message = readError(xml, true, &console);
  EXPECT_EQ(message.rfind(xml + ": could not be read (", 0), 0u) << message;
  EXPECT_EQ(console, "");
}

TEST(vtkDCMeshReaderHostileInput, DamagedFilesOfTheCoreFormatsNameTheFile)
{
  const std::string ply = outputPath("header_only.ply");
  writeFile(ply,
    "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
    "property float y\nproperty float z\nelement face 12\n"
    "property list uchar int vertex_indices\nend_header\n");
  EXPECT_EQ(readError(ply).rfind(ply + ": truncated", 0), 0u);
  const std::string stl = outputPath("truncated.stl");
  writeFile(
    stl, densecorr::testing::writeBinarySTL(densecorr::testing::cgalMesh("sphere")).substr(0, 500));
  EXPECT_EQ(readError(stl).rfind(stl + ": truncated", 0), 0u);
  const std::string off = outputPath("huge.off");
  writeFile(off, "OFF\n999999999 999999999 0\n0 0 0\n3 0 0 0\n");
  EXPECT_EQ(readError(off).rfind(off + ":2: truncated or damaged", 0), 0u);
}
