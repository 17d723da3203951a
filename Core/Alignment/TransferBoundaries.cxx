// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/TransferBoundaries.h"

#include "GatheredPart.h"

#include "densecorr/AutomaticSlits.h"
#include "densecorr/BoundaryTransfer.h"
#include "densecorr/Parallel.h"

#include <sstream>

namespace densecorr
{

BoundaryTransferTable::BoundaryTransferTable(int parts)
  : gaveBoundary(Indices::Zero(parts))
  , flipped(Indices::Zero(parts))
  , repaired(Indices::Zero(parts))
  , liftedEars(Indices::Zero(parts))
  , commonDisk(Indices::Zero(parts))
  , untangled(Indices::Zero(parts))
  , openedBoundary(Indices::Zero(parts))
  , partner(Indices::Zero(parts))
{
}

namespace
{
/// One side's parts, for the pairs to read from and write to.
struct SideParts
{
  SegmentedMesh& mesh;
  std::vector<PartIndex> parts;
  const char* name;
};

void requireStretch(const SideParts& side)
{
  if (side.mesh.partStretchL2.size() != static_cast<Eigen::Index>(side.parts.size()) ||
    side.mesh.partStretchLinf.size() != static_cast<Eigen::Index>(side.parts.size()))
  {
    throw Error(std::string(side.name) + ": has no stretch for each of its " +
      std::to_string(side.parts.size()) + " parts; flatten it first (stage 2)");
  }
}

bool targetIsReference(
  ReferenceRule rule, const SideParts& source, int p, const SideParts& target, int q)
{
  if (rule != ReferenceRule::LowerDistortion)
  {
    return rule == ReferenceRule::Target;
  }
  const double sourceL2 = source.mesh.partStretchL2[p];
  const double targetL2 = target.mesh.partStretchL2[q];
  if (sourceL2 != targetL2)
  {
    return targetL2 < sourceL2;
  }
  return target.mesh.partStretchLinf[q] < source.mesh.partStretchLinf[p];
}

std::string pairName(int p, int q)
{
  return "source part " + std::to_string(p) + " and target part " + std::to_string(q) + ": ";
}

/// Why source part p and target part q went onto the common disk, and the
/// tips without a landmark that their flattenings (stage 2's, as long as
/// the pair's result is not written) shrink, where a landmark would let a
/// slit in.
std::string commonDiskWarning(
  int p, int q, CommonDisk why, const SideParts& source, const SideParts& target)
{
  std::ostringstream text;
  text << pairName(p, q)
       << "both went onto a common disk, which keeps neither part's flattened shape: "
       << describeCommonDisk(why);
  const double areaScale = SlitOptions{}.areaScale;
  std::string tips;
  for (const auto& [side, part] : {std::pair{&source, p}, std::pair{&target, q}})
  {
    const std::string named =
      describeUnlabelledTips(unlabelledTips(side->mesh, side->parts[part], areaScale), side->name);
    tips += (tips.empty() || named.empty() ? "" : "; ") + named;
  }
  if (!tips.empty())
  {
    text << "; the flattenings shrink these tips without a landmark below " << areaScale
         << " of the part's mean area: " << tips;
  }
  return text.str();
}

/// Writes pair p's result into both sides and their tables.
void record(int p, int q, bool fromTarget, const BoundaryTransferResult& result, SideParts& source,
  SideParts& target, TransferBoundariesResult& tables)
{
  SideParts& moving = fromTarget ? source : target;
  SideParts& reference = fromTarget ? target : source;
  const int movingIndex = fromTarget ? p : q;
  const int referenceIndex = fromTarget ? q : p;
  const bool onDisk = result.commonDisk != CommonDisk::No;
  if (onDisk)
  {
    tables.warnings.push_back(commonDiskWarning(p, q, result.commonDisk, source, target));
  }
  moving.parts[movingIndex].scatter(result.uv, moving.mesh.planar);
  if (result.referenceUV.rows() > 0)
  {
    reference.parts[referenceIndex].scatter(result.referenceUV, reference.mesh.planar);
  }
  auto& movingTable = fromTarget ? tables.source : tables.target;
  auto& referenceTable = fromTarget ? tables.target : tables.source;
  referenceTable.gaveBoundary[referenceIndex] = 1;
  movingTable.flipped[movingIndex] = result.flipped;
  movingTable.repaired[movingIndex] = result.repairedVertices;
  movingTable.liftedEars[movingIndex] = result.liftedEars;
  movingTable.commonDisk[movingIndex] = onDisk ? 1 : 0;
  referenceTable.commonDisk[referenceIndex] = onDisk ? 1 : 0;
  movingTable.untangled[movingIndex] = result.untangled ? 1 : 0;
  movingTable.openedBoundary[movingIndex] = result.openedBoundary ? 1 : 0;
  referenceTable.openedBoundary[referenceIndex] = result.openedBoundary ? 1 : 0;
  tables.source.partner[p] = q;
  tables.target.partner[q] = p;
  if (result.flipped > 0)
  {
    tables.warnings.push_back(pairName(p, q) + std::to_string(result.flipped) +
      " triangles stay folded after the boundary transfer");
  }
}
} // namespace

TransferBoundariesResult transferBoundaries(SegmentedMesh& source, SegmentedMesh& target,
  const PartPairing& pairing, ReferenceRule rule, const std::function<void(double)>& progress)
{
  SideParts sourceSide{source, indexParts(source, "source"), "source"};
  SideParts targetSide{target, indexParts(target, "target"), "target"};
  requireStretch(sourceSide);
  requireStretch(targetSide);
  const int parts = static_cast<int>(sourceSide.parts.size());
  std::vector<BoundaryTransferResult> results(parts);
  std::vector<char> fromTarget(parts);
  // transferBoundary has no progress of its own: the loop reports the pairs
  // done, and a cancel starts no further pair.
  parallelForParts(
    parts,
    [&](int p, const std::function<void(double)>&)
    {
      const int q = pairing.targetOfSource[p];
      fromTarget[p] = targetIsReference(rule, sourceSide, p, targetSide, q);
      const SideParts& referenceSide = fromTarget[p] ? targetSide : sourceSide;
      const SideParts& movingSide = fromTarget[p] ? sourceSide : targetSide;
      const GatheredPart reference(referenceSide.mesh, referenceSide.parts[fromTarget[p] ? q : p]);
      const GatheredPart moving(movingSide.mesh, movingSide.parts[fromTarget[p] ? p : q]);
      try
      {
        results[p] = transferBoundary(reference.view(), moving.view(), source.landmarkNames);
      }
      catch (const Error& error)
      {
        throw Error("source part " + std::to_string(p) + " and target part " + std::to_string(q) +
          ": " + error.what());
      }
    },
    progress);
  TransferBoundariesResult tables{BoundaryTransferTable(parts),
    BoundaryTransferTable(static_cast<int>(targetSide.parts.size())), {}};
  for (int p = 0; p < parts; ++p)
  {
    record(p, pairing.targetOfSource[p], fromTarget[p], results[p], sourceSide, targetSide, tables);
  }
  return tables;
}

} // namespace densecorr
