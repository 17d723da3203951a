// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCMeshReader
 * @brief   reads a surface mesh in any format densecorr accepts
 *
 * .vtp, .vtk (legacy polydata), .ply, .obj, .stl and .off (read by densecorr
 * itself). Polygons become fans from their first corner, in order, so that
 * face indices match FORMATS.md; point order is never changed. With Validate
 * on (the default) the mesh is checked: empty, non-finite coordinates,
 * non-manifold or misoriented edges, non-manifold vertices, degenerate or
 * duplicate triangles fail the update; unreferenced points and several
 * components are reported as warnings and in ValidationSummary.
 *
 * Texture coordinates: those of a .vtp or .vtk file are its point data's
 * TCoords, as VTK reads them. An .obj file whose faces give each vertex one
 * `vt` has them as point TCoords too, a 2-component vtkDoubleArray named
 * "TCoords" (vtkOBJReader's name); one whose faces cannot (a texture seam: a
 * vertex with two different `vt`) has none, and the reason, naming the file,
 * the line and the vertex, as the one value of a field-data vtkStringArray
 * named GetTextureCoordinatesProblemName(), for whoever asks for them
 * (vtkDCAttributeTransfer's TransferTextureCoordinates) to report.
 */
#ifndef vtkDCMeshReader_h
#define vtkDCMeshReader_h

#include "DenseCorrCommonModule.h"
#include "vtkDCAlgorithm.h"

#include <string>

class DENSECORRCOMMON_EXPORT vtkDCMeshReader : public vtkDCAlgorithm
{
public:
  static vtkDCMeshReader* New();
  vtkTypeMacro(vtkDCMeshReader, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Check the mesh and fail on problems the pipeline cannot work with (default on).
  vtkSetMacro(Validate, bool);
  vtkGetMacro(Validate, bool);
  vtkBooleanMacro(Validate, bool);
  ///@}

  /// The validation report of the last read (counts of every problem found).
  const char* GetValidationSummary() const { return this->ValidationSummary.c_str(); }

  /// The field-data array that says why an .obj file's texture coordinates
  /// could not be held per point ("TextureCoordinatesProblem").
  static const char* GetTextureCoordinatesProblemName();

  /// Whether FileName has an extension this reader knows.
  static bool CanReadFile(const char* fileName);

  vtkDCMeshReader(const vtkDCMeshReader&) = delete;
  void operator=(const vtkDCMeshReader&) = delete;

protected:
  vtkDCMeshReader();
  ~vtkDCMeshReader() override;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  char* FileName = nullptr;
  bool Validate = true;
  std::string ValidationSummary;
};

#endif
