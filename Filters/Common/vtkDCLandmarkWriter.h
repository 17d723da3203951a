// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCLandmarkWriter
 * @brief   writes landmarks as data to a landmark file
 *
 * Input 0 is a mesh's landmarks as data (FORMATS.md, "Landmarks as VTK
 * data": vtkDCLandmarkReader's or vtkDCPickedLandmarks' output).
 * - Alone, they are written as a file of one mesh's landmarks, in the
 *   format FileName's ending gives: 3D Slicer markups (`.mrk.json`: the
 *   points on no path as a point list, each closed path a closed curve,
 *   each open path an open curve (`Curve`), in LPS) or CSV (`name,x,y,z`,
 *   no paths), as
 *   `densecorr map --source-landmarks`/`--target-landmarks` and 3D Slicer
 *   read them.
 * - With the other mesh's on input 1 (input 0 the source's, input 1 the
 *   target's), they are paired by name, in the source's order, as per-mesh
 *   landmark files are (a mesh without closed paths takes the other's, and
 *   one without open paths the other's open paths), and
 *   written as a densecorr `*.landmarks.json` file, each location a point.
 *
 * The file appears whole or not at all: an error (a pairing that fails,
 * what the format cannot hold, a failed write) leaves what was there as it
 * was, and is reported through vtkErrorMacro and GetLastError().
 */
#ifndef vtkDCLandmarkWriter_h
#define vtkDCLandmarkWriter_h

#include "DenseCorrCommonModule.h"

#include <vtkWriter.h>

#include <string>

class DENSECORRCOMMON_EXPORT vtkDCLandmarkWriter : public vtkWriter
{
public:
  static vtkDCLandmarkWriter* New();
  vtkTypeMacro(vtkDCLandmarkWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The landmark file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The message of the last failed write; empty after a successful one.
  const char* GetLastError() const { return this->LastError.c_str(); }

  vtkDCLandmarkWriter(const vtkDCLandmarkWriter&) = delete;
  void operator=(const vtkDCLandmarkWriter&) = delete;

protected:
  vtkDCLandmarkWriter();
  ~vtkDCLandmarkWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  char* FileName = nullptr;
  std::string LastError;
};

#endif
