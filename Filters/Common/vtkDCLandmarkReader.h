// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCLandmarkReader
 * @brief   reads one mesh's landmarks from any landmark file densecorr accepts
 *
 * FileName is a densecorr landmark file (`*.landmarks.json`, of which Side
 * chooses the source's or the target's locations) or a file of one mesh's
 * landmarks: 3D Slicer markups (`.mrk.json`), 3D Slicer's `.fcsv`, or CSV
 * (FORMATS.md). The output is the landmarks as data (FORMATS.md,
 * "Landmarks as VTK data"): a point and a vertex cell per landmark, point
 * data `LandmarkName`, field data `ClosedPaths` and `ClosedPathsOffsets`,
 * and `OpenPaths` and `OpenPathsOffsets` for the open paths (slits).
 * vtkDCPathCutter, vtkDCDenseCorrespondence and vtkDCIsopointEvaluator take
 * it on their landmark input ports.
 *
 * The mesh on the optional input is the landmarks' mesh: with it, each
 * landmark is placed on the surface (a vertex or face location at its
 * point, a position snapped to the closest point, FORMATS.md), so that the
 * output lies on the mesh. Without it, positions are given as the file
 * writes them, and a densecorr file's vertex or face locations fail the
 * update, naming the landmark.
 */
#ifndef vtkDCLandmarkReader_h
#define vtkDCLandmarkReader_h

#include "DenseCorrCommonModule.h"
#include "vtkDCAlgorithm.h"

class DENSECORRCOMMON_EXPORT vtkDCLandmarkReader : public vtkDCAlgorithm
{
public:
  static vtkDCLandmarkReader* New();
  vtkTypeMacro(vtkDCLandmarkReader, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The landmark file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  enum SideType
  {
    SOURCE = 0,
    TARGET = 1
  };
  ///@{
  /// Which side of a densecorr landmark file to read (default SOURCE); a
  /// file of one mesh's landmarks has one side only.
  vtkSetClampMacro(Side, int, SOURCE, TARGET);
  vtkGetMacro(Side, int);
  void SetSideToSource() { this->SetSide(SOURCE); }
  void SetSideToTarget() { this->SetSide(TARGET); }
  ///@}

  /// Whether FileName has a name of a landmark file this reader knows.
  static bool CanReadFile(const char* fileName);

  vtkDCLandmarkReader(const vtkDCLandmarkReader&) = delete;
  void operator=(const vtkDCLandmarkReader&) = delete;

protected:
  vtkDCLandmarkReader();
  ~vtkDCLandmarkReader() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  char* FileName = nullptr;
  int Side = SOURCE;
};

#endif
