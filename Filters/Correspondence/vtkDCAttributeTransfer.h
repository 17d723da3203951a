// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCAttributeTransfer
 * @brief   carries point and cell arrays from one mesh to the other through a map
 *
 * Input 0 (SetMeshConnection) is the mesh whose arrays are carried: the very
 * mesh that was mapped (same points, same triangles), with arrays of its
 * own (segment labels, thickness, colours). Input 1 (SetMapConnection) is
 * the other mesh's mapping file, as `densecorr map` writes it
 * (target_to_source.vtp to carry from the source to the target,
 * source_to_target.vtp the other way; FORMATS.md). The output is that other
 * mesh with the carried arrays added, under the same names and types.
 *
 * Point arrays: a point takes the values at the corners of the triangle
 * holding its image, weighted by the image's barycentric weights (scalars,
 * vectors, any number of components); integer arrays (labels) take the
 * value of the corner with the largest weight instead, never a blend.
 * Cell arrays: a triangle takes the value of the triangle closest to the
 * image of its centroid (the mean of its corners' images). Points without an
 * image get NaN, or -1 in integer arrays.
 *
 * Which arrays: those named with AddArrayName (point or cell arrays of
 * input 0); none named, every numeric point and cell array but the map's
 * own. Naming an array input 0 does not have is an error.
 *
 * Texture coordinates: with TransferTextureCoordinates on, the active point
 * TCoords of input 0 are carried (and only they, unless arrays are also
 * named), always blended barycentrically, even when stored as integers,
 * and they are the output's active TCoords: a textured mesh gives its
 * texture to the other. Input 0 without point TCoords is then an error,
 * which gives vtkDCMeshReader's reason where it left an .obj without them
 * (a texture seam: a vertex with several `vt`).
 */
#ifndef vtkDCAttributeTransfer_h
#define vtkDCAttributeTransfer_h

#include "DenseCorrCorrespondenceModule.h"
#include "vtkDCAlgorithm.h"

#include <string>
#include <vector>

class DENSECORRCORRESPONDENCE_EXPORT vtkDCAttributeTransfer : public vtkDCAlgorithm
{
public:
  static vtkDCAttributeTransfer* New();
  vtkTypeMacro(vtkDCAttributeTransfer, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh whose arrays are carried (input 0) and the other mesh's
  /// mapping file (input 1).
  void SetMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetMeshData(vtkDataObject* mesh) { this->SetInputData(0, mesh); }
  void SetMapConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetMapData(vtkDataObject* map) { this->SetInputData(1, map); }
  ///@}

  ///@{
  /// The arrays to carry (point or cell arrays of input 0); none: all.
  void AddArrayName(const char* name);
  void ClearArrayNames();
  int GetNumberOfArrayNames() const { return static_cast<int>(this->ArrayNames.size()); }
  const char* GetArrayName(int i) const;
  ///@}

  ///@{
  /// Carry the texture coordinates of input 0 (its active point TCoords),
  /// as the output's texture coordinates; with no array named, only them
  /// (default off).
  vtkSetMacro(TransferTextureCoordinates, bool);
  vtkGetMacro(TransferTextureCoordinates, bool);
  vtkBooleanMacro(TransferTextureCoordinates, bool);
  ///@}

  vtkDCAttributeTransfer(const vtkDCAttributeTransfer&) = delete;
  void operator=(const vtkDCAttributeTransfer&) = delete;

protected:
  vtkDCAttributeTransfer();
  ~vtkDCAttributeTransfer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  std::vector<std::string> ArrayNames;
  bool TransferTextureCoordinates = false;
};

#endif
