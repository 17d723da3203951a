// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCBoundaryTransfer.h"

#include "vtkDCFlatPair.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/BoundaryTransfer.h"
#include "densecorr/Parallel.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <vector>

vtkStandardNewMacro(vtkDCBoundaryTransfer);

namespace
{
using densecorr::Indices;

/// Whether the target's flattening of a pair is the reference.
bool targetIsReference(
  int rule, const densecorr::vtk::FlatPair& pair, int sourcePart, int targetPart)
{
  if (rule != vtkDCBoundaryTransfer::LOWER_DISTORTION)
  {
    return rule == vtkDCBoundaryTransfer::TARGET;
  }
  const double sourceL2 = pair.source.partValue("PartStretchL2", sourcePart);
  const double targetL2 = pair.target.partValue("PartStretchL2", targetPart);
  if (sourceL2 != targetL2)
  {
    return targetL2 < sourceL2;
  }
  return pair.target.partValue("PartStretchLinf", targetPart) <
    pair.source.partValue("PartStretchLinf", sourcePart);
}

/// One part's points, gathered from its side, for a densecorr::FlatPart.
struct GatheredPart
{
  GatheredPart(const densecorr::vtk::FlatSide& side, int part)
    : positions(side.parts[part].gather(side.positions))
    , uv(side.parts[part].gather(side.uv))
    , landmark(side.parts[part].gather(side.landmark))
    , triangles(side.parts[part].triangles)
  {
  }
  densecorr::FlatPart view() const { return {positions, uv, triangles, landmark}; }

  const densecorr::Points positions;
  const densecorr::Points2 uv;
  const Indices landmark;
  const densecorr::Triangles& triangles;
};

/// Per-part figures of one side, stored as field data at the end.
struct SideTable
{
  explicit SideTable(std::size_t parts)
    : gaveBoundary(Indices::Zero(static_cast<Eigen::Index>(parts)))
    , flipped(Indices::Zero(static_cast<Eigen::Index>(parts)))
    , repaired(Indices::Zero(static_cast<Eigen::Index>(parts)))
    , liftedEars(Indices::Zero(static_cast<Eigen::Index>(parts)))
    , commonDisk(Indices::Zero(static_cast<Eigen::Index>(parts)))
    , partner(Indices::Zero(static_cast<Eigen::Index>(parts)))
  {
  }
  Indices gaveBoundary, flipped, repaired, liftedEars, commonDisk, partner;

  void store(vtkFieldData* field) const
  {
    field->AddArray(densecorr::vtk::intArray("PartGaveBoundary", gaveBoundary));
    field->AddArray(densecorr::vtk::intArray("PartTransferFlipped", flipped));
    field->AddArray(densecorr::vtk::intArray("PartTransferRepaired", repaired));
    field->AddArray(densecorr::vtk::intArray("PartTransferLiftedEars", liftedEars));
    field->AddArray(densecorr::vtk::intArray("PartTransferCommonDisk", commonDisk));
    field->AddArray(densecorr::vtk::intArray("PartPartner", partner));
  }
};
} // namespace

void vtkDCBoundaryTransfer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto pair = densecorr::vtk::readFlatPair(
    vtkPolyData::GetData(inputVector[0], 0), vtkPolyData::GetData(inputVector[1], 0));
  densecorr::Points2 sourceUV = pair.source.uv;
  densecorr::Points2 targetUV = pair.target.uv;
  SideTable sourceTable(pair.source.parts.size());
  SideTable targetTable(pair.target.parts.size());
  const int parts = static_cast<int>(pair.source.parts.size());
  std::vector<densecorr::BoundaryTransferResult> results(parts);
  std::vector<char> fromTarget(parts);
  // transferBoundary has no progress of its own: this thread checks for an
  // abort while the parts run, and a cancel starts no further part.
  PartProgress progress(this, parts);
  densecorr::parallelFor(
    parts,
    [&](int p)
    {
      const int q = pair.pairing.targetOfSource[p];
      fromTarget[p] = targetIsReference(this->Reference, pair, p, q);
      const auto& referenceSide = fromTarget[p] ? pair.target : pair.source;
      const auto& movingSide = fromTarget[p] ? pair.source : pair.target;
      const GatheredPart reference(referenceSide, fromTarget[p] ? q : p);
      const GatheredPart moving(movingSide, fromTarget[p] ? p : q);
      try
      {
        results[p] =
          densecorr::transferBoundary(reference.view(), moving.view(), pair.landmarkNames);
      }
      catch (const densecorr::Error& error)
      {
        throw densecorr::Error("source part " + std::to_string(p) + " and target part " +
          std::to_string(q) + ": " + error.what());
      }
    },
    progress.Finished(), 0, progress.Poll());

  for (int p = 0; p < parts; ++p)
  {
    const int q = pair.pairing.targetOfSource[p];
    const auto& result = results[p];
    const int movingIndex = fromTarget[p] ? p : q;
    const int referenceIndex = fromTarget[p] ? q : p;
    (fromTarget[p] ? pair.source : pair.target)
      .parts[movingIndex]
      .scatter(result.uv, fromTarget[p] ? sourceUV : targetUV);
    const bool onDisk = result.referenceUV.rows() > 0;
    if (onDisk)
    {
      (fromTarget[p] ? pair.target : pair.source)
        .parts[referenceIndex]
        .scatter(result.referenceUV, fromTarget[p] ? targetUV : sourceUV);
    }
    auto& movingTable = fromTarget[p] ? sourceTable : targetTable;
    auto& referenceTable = fromTarget[p] ? targetTable : sourceTable;
    referenceTable.gaveBoundary[referenceIndex] = 1;
    movingTable.flipped[movingIndex] = result.flipped;
    movingTable.repaired[movingIndex] = result.repairedVertices;
    movingTable.liftedEars[movingIndex] = result.liftedEars;
    movingTable.commonDisk[movingIndex] = onDisk ? 1 : 0;
    referenceTable.commonDisk[referenceIndex] = onDisk ? 1 : 0;
    sourceTable.partner[p] = q;
    targetTable.partner[q] = p;
    if (result.flipped > 0)
    {
      vtkWarningMacro(<< "source part " << p << " and target part " << q << ": " << result.flipped
                      << " triangles stay folded after the boundary transfer");
    }
  }
  auto source = densecorr::vtk::withPlanarPoints(pair.source, sourceUV);
  auto target = densecorr::vtk::withPlanarPoints(pair.target, targetUV);
  sourceTable.store(source->GetFieldData());
  targetTable.store(target->GetFieldData());
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(source);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(target);
}

void vtkDCBoundaryTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const rules[] = {"lower distortion", "source", "target"};
  os << indent << "Reference: " << rules[this->Reference] << "\n";
}
