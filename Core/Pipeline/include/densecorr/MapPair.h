// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MapPair_h
#define densecorr_MapPair_h

#include "densecorr/AutomaticSlits.h"
#include "densecorr/CorrespondenceMap.h"
#include "densecorr/DeformByCages.h"
#include "densecorr/FlattenParts.h"
#include "densecorr/Landmarks.h"
#include "densecorr/RefineMaps.h"
#include "densecorr/SegmentMesh.h"
#include "densecorr/TransferBoundaries.h"

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace densecorr
{

/// The stages that mapPair runs, in order (docs/ARCHITECTURE.md numbers
/// them 1-5, the refinement 4b; cutting and flattening run once per side).
enum class MapStage
{
  CutSource,
  CutTarget,
  FlattenSource,
  FlattenTarget,
  BoundaryTransfer,
  CageDeformation,
  MapRefinement,
  CorrespondenceExtraction
};
constexpr int mapStageCount = 8;

/// The name of a stage, e.g. "cut source".
const char* mapStageName(MapStage stage);

/// The share of the whole job a stage takes, roughly (for progress bars),
/// and the sum of the shares of the stages before it.
double mapStageWeight(MapStage stage);
double mapStageStart(MapStage stage);

/// A warning of one stage: something the user should know that did not
/// stop the job.
struct StageWarning
{
  MapStage stage;
  std::string text;
};

struct MapOptions
{
  /// Stage 1, both sides (its progress is ignored: see `progress`).
  SegmentOptions cut;
  /// Stage 1: whether to add slits to the interior landmarks that the
  /// source's flattening shrinks to nothing (automaticSlits), and the rule.
  /// The source is then cut and flattened once more with them, and the
  /// target cut with them.
  bool automaticSlits = true;
  SlitOptions slits;
  /// Stage 2, both sides.
  ABFOptions flatten;
  /// Stage 3.
  ReferenceRule reference = ReferenceRule::LowerDistortion;
  /// Stage 4.
  CageOptions cage;
  /// Stage 4b: whether to run it, and how (its progress is ignored). Off by
  /// default: on the suite's pairs it lowers the map's isometric distortion
  /// but raises the ground-truth error on more cases than it lowers it
  /// (docs/METHOD.md, stage 4b).
  bool refine = false;
  MapRefinementOptions refinement;
  /// Stage 5. The stages before it align every part, so a point outside its
  /// partner can only come from a fold they reported: its closest triangle
  /// is then the best image there is, not a reason to lose the whole map.
  double outsideTolerance = std::numeric_limits<double>::infinity();
  /// Called with the fraction of the whole job done, in [0, 1]; it may
  /// throw densecorr::Cancelled to stop (Parallel.h).
  std::function<void(double)> progress;
};

/// One side of the job: what each stage made of it.
struct MappedSide
{
  /// Stage 1's result; its `mesh` is then carried through stages 2-4, so
  /// that at the end it is the aligned segmented mesh.
  Segmentation segmentation;
  /// Stage 2's per-part figures (segmentation.mesh.planar holds the final
  /// planar positions, not these).
  FlattenedParts flattening;
  /// The map of this side's cut-mesh points to the other side: its first
  /// segmentation.mesh.ownPoints rows are the input mesh's points.
  PointMap map;
};

struct MapResult
{
  MappedSide source;
  MappedSide target;
  /// The open paths automaticSlits added, after the landmark file's own.
  std::vector<AutomaticSlit> automaticSlits;
  PartPairing pairing;
  TransferBoundariesResult boundaryTransfer;
  DeformByCagesResult cages;
  /// Empty parts when the refinement did not run.
  RefineMapsResult refinement;
  std::vector<StageWarning> warnings;
  /// Wall time of each stage, in MapStage order.
  std::array<double, mapStageCount> seconds{};
};

/// The whole job without VTK (stages 1-5, docs/ARCHITECTURE.md): cuts both
/// meshes along the closed and open paths of `landmarks` (and the automatic
/// slits), flattens every part,
/// aligns each pair (boundary transfer, then cage deformation) and reads the
/// dense correspondence off the aligned flattenings, both ways. Names for
/// messages: "source mesh" and "target mesh". Throws densecorr::Error naming
/// the stage and what is wrong, densecorr::Cancelled when `progress` does.
MapResult mapPair(const TriangleMesh& source, const TriangleMesh& target,
  const LandmarkFile& landmarks, const MapOptions& options = {});

} // namespace densecorr

#endif
