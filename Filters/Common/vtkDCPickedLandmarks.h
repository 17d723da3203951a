// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCPickedLandmarks
 * @brief   names points of a mesh (picked in ParaView, say) as its landmarks
 *
 * The landmarks of one mesh from points of the input: those given by
 * AddPointId(), in the order added (e.g. as a user picks them one at a
 * time), or, with none given, every point of the input in order (e.g. the
 * output of ParaView's Extract Selection of picked points). Landmark k is
 * called the k-th name given with AddLandmarkName(), or "L<k+1>" beyond
 * them, so that two meshes picked in the same order pair up without names.
 * Each AddClosedPath() names the landmarks of a closed path, in order,
 * separated by spaces or commas, and each AddOpenPath() those of an open path
 * (a slit: from a landmark on a closed path or on an earlier open path to
 * its tip; FORMATS.md, `open_paths`) alike.
 *
 * The output is the landmarks as data (FORMATS.md, "Landmarks as VTK
 * data"), as vtkDCLandmarkReader gives them: the landmark input of
 * vtkDCPathCutter, vtkDCDenseCorrespondence and vtkDCIsopointEvaluator,
 * and of vtkDCLandmarkWriter to save them as a landmark file.
 */
#ifndef vtkDCPickedLandmarks_h
#define vtkDCPickedLandmarks_h

#include "DenseCorrCommonModule.h"
#include "vtkDCAlgorithm.h"

#include <string>
#include <vector>

class DENSECORRCOMMON_EXPORT vtkDCPickedLandmarks : public vtkDCAlgorithm
{
public:
  static vtkDCPickedLandmarks* New();
  vtkTypeMacro(vtkDCPickedLandmarks, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The input's points that are landmarks, in landmark order (none: all).
  void AddPointId(vtkIdType id);
  void ClearPointIds();
  int GetNumberOfPointIds() const { return static_cast<int>(this->PointIds.size()); }
  vtkIdType GetPointId(int i) const;
  ///@}

  ///@{
  /// The landmarks' names, in landmark order ("L<k+1>" for those not named).
  void AddLandmarkName(const char* name);
  void ClearLandmarkNames();
  int GetNumberOfLandmarkNames() const { return static_cast<int>(this->LandmarkNames.size()); }
  const char* GetLandmarkName(int i) const;
  ///@}

  ///@{
  /// The closed paths, each the names of its landmarks in order.
  void AddClosedPath(const char* names);
  void ClearClosedPaths();
  int GetNumberOfClosedPaths() const { return static_cast<int>(this->ClosedPaths.size()); }
  const char* GetClosedPath(int i) const;
  ///@}

  ///@{
  /// The open paths (slits), in order, each the names of its landmarks from
  /// its start (on a closed path or on an earlier open path) to its tip.
  void AddOpenPath(const char* names);
  void ClearOpenPaths();
  int GetNumberOfOpenPaths() const { return static_cast<int>(this->OpenPaths.size()); }
  const char* GetOpenPath(int i) const;
  ///@}

  vtkDCPickedLandmarks(const vtkDCPickedLandmarks&) = delete;
  void operator=(const vtkDCPickedLandmarks&) = delete;

protected:
  vtkDCPickedLandmarks();
  ~vtkDCPickedLandmarks() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  /// Empties `list`, a modification only when it held anything.
  void ClearList(std::vector<std::string>& list);
  /// Item i of `list`, or "" out of range.
  static const char* ItemOf(const std::vector<std::string>& list, int i);

  std::vector<vtkIdType> PointIds;
  std::vector<std::string> LandmarkNames;
  std::vector<std::string> ClosedPaths;
  std::vector<std::string> OpenPaths;
};

#endif
