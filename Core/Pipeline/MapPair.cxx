// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MapPair.h"

#include <chrono>
#include <optional>

namespace densecorr
{

const char* mapStageName(MapStage stage)
{
  static const char* const names[mapStageCount] = {"cut source", "cut target", "flatten source",
    "flatten target", "boundary transfer", "cage deformation", "map refinement",
    "correspondence extraction"};
  return names[static_cast<int>(stage)];
}

double mapStageWeight(MapStage stage)
{
  static const double weights[mapStageCount] = {0.07, 0.07, 0.28, 0.28, 0.07, 0.07, 0.1, 0.06};
  return weights[static_cast<int>(stage)];
}

double mapStageStart(MapStage stage)
{
  double sum = 0.0;
  for (int s = 0; s < static_cast<int>(stage); ++s)
  {
    sum += mapStageWeight(static_cast<MapStage>(s));
  }
  return sum;
}

namespace
{
/// Runs the stages one after the other: times them, reports their progress
/// as the job's, names them in their errors and collects their warnings.
class StageRunner
{
public:
  StageRunner(const std::function<void(double)>& progress, MapResult& result)
    : Progress(progress)
    , Result(result)
  {
  }

  /// Runs `work(progress)` as stage `stage`; returns what it returns.
  template <typename Work>
  auto run(MapStage stage, Work&& work)
  {
    const int s = static_cast<int>(stage);
    const auto start = std::chrono::steady_clock::now();
    const std::function<void(double)> progress = [this, stage](double fraction)
    {
      if (this->Progress)
      {
        this->Progress(mapStageStart(stage) + mapStageWeight(stage) * fraction);
      }
    };
    progress(0.0);
    try
    {
      auto value = work(progress);
      this->Result.seconds[s] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return value;
    }
    catch (const Error& error)
    {
      throw Error(std::string(mapStageName(stage)) + ": " + error.what());
    }
  }

  void warn(MapStage stage, const std::vector<std::string>& texts)
  {
    for (const auto& text : texts)
    {
      this->Result.warnings.push_back({stage, text});
    }
  }

private:
  const std::function<void(double)>& Progress;
  MapResult& Result;
};

Segmentation cut(const TriangleMesh& mesh, const LandmarkFile& landmarks, Side side,
  SegmentOptions options, const std::function<void(double)>& progress)
{
  const std::string meshName = std::string(sideName(side)) + " mesh";
  options.cut.progress = progress;
  return segmentMesh(mesh, makeCutInput(landmarks, side, mesh, meshName), options, meshName);
}

FlattenedParts flatten(
  SegmentedMesh& mesh, ABFOptions options, const std::function<void(double)>& progress)
{
  options.progress = progress;
  FlattenedParts flat = flattenParts(mesh.position, mesh.triangles, mesh.partOfTriangle, options);
  applyFlattening(flat, mesh);
  return flat;
}

/// The progress of a step that takes the share [from, to] of a stage.
std::function<void(double)> share(
  const std::function<void(double)>& progress, double from, double to)
{
  return [&progress, from, to](double fraction) { progress(from + (to - from) * fraction); };
}

/// Stage 1 of the source as it was before the slits, kept in case the
/// other side cannot be cut with them.
struct UnslitSource
{
  Segmentation segmentation;
  FlattenedParts flattening;
};

/// Stage 1 of the source with the automatic slits: the source cut with the
/// slits its flattening asks for (`slits`), which `landmarks` gains for
/// both sides. `unslit` keeps the cut and flattening they were decided on,
/// which stage 2 then need not make again where none is needed. Slits that
/// cannot be cut are left out, and `warnings` says why.
Segmentation cutSourceWithSlits(const TriangleMesh& mesh, const MapOptions& options,
  const std::function<void(double)>& progress, LandmarkFile& landmarks,
  std::vector<AutomaticSlit>& slits, std::optional<UnslitSource>& unslit,
  std::vector<std::string>& warnings)
{
  unslit.emplace();
  unslit->segmentation = cut(mesh, landmarks, Side::Source, options.cut, share(progress, 0.0, 0.2));
  unslit->flattening =
    flatten(unslit->segmentation.mesh, options.flatten, share(progress, 0.2, 0.9));
  slits = automaticSlits(unslit->segmentation.mesh, landmarks, options.slits);
  if (slits.empty())
  {
    return unslit->segmentation;
  }
  try
  {
    Segmentation slit =
      cut(mesh, withSlits(landmarks, slits), Side::Source, options.cut, share(progress, 0.9, 1.0));
    landmarks = withSlits(landmarks, slits);
    warnings.push_back(describeSlits(landmarks, slits));
    return slit;
  }
  catch (const Error& error)
  {
    warnings.push_back(slitsLeftOut(landmarks, slits, error.what()));
    slits.clear();
    return unslit->segmentation;
  }
}

CorrespondenceOptions extractionOptions(double outsideTolerance,
  const std::vector<std::string>& landmarkNames, const std::function<void(double)>& progress)
{
  CorrespondenceOptions extraction;
  extraction.outsideTolerance = outsideTolerance;
  extraction.landmarkNames = landmarkNames;
  extraction.progress = progress;
  return extraction;
}
} // namespace

MapResult mapPair(const TriangleMesh& source, const TriangleMesh& target,
  const LandmarkFile& landmarks, const MapOptions& options)
{
  MapResult result;
  StageRunner stages(options.progress, result);
  SegmentedMesh& from = result.source.segmentation.mesh;
  SegmentedMesh& to = result.target.segmentation.mesh;
  LandmarkFile cutWith = landmarks;
  std::optional<UnslitSource> unslit;
  std::vector<std::string> slitWarnings;
  result.source.segmentation = stages.run(MapStage::CutSource,
    [&](const auto& progress)
    {
      return options.automaticSlits ? cutSourceWithSlits(source, options, progress, cutWith,
                                        result.automaticSlits, unslit, slitWarnings)
                                    : cut(source, cutWith, Side::Source, options.cut, progress);
    });
  stages.warn(MapStage::CutSource, result.source.segmentation.warnings);
  stages.warn(MapStage::CutSource, slitWarnings);
  result.target.segmentation = stages.run(MapStage::CutTarget,
    [&](const auto& progress)
    {
      try
      {
        return cut(target, cutWith, Side::Target, options.cut, progress);
      }
      catch (const Error& error)
      {
        if (result.automaticSlits.empty())
        {
          throw;
        }
        result.warnings.push_back(
          {MapStage::CutTarget, slitsLeftOut(landmarks, result.automaticSlits, error.what())});
        result.automaticSlits.clear();
        cutWith = landmarks;
        result.source.segmentation = unslit->segmentation;
        return cut(target, cutWith, Side::Target, options.cut, progress);
      }
    });
  stages.warn(MapStage::CutTarget, result.target.segmentation.warnings);
  result.source.flattening = stages.run(MapStage::FlattenSource,
    [&](const auto& progress)
    {
      return unslit && result.automaticSlits.empty() ? std::move(unslit->flattening)
                                                     : flatten(from, options.flatten, progress);
    });
  stages.warn(MapStage::FlattenSource, result.source.flattening.warnings);
  result.target.flattening = stages.run(MapStage::FlattenTarget,
    [&](const auto& progress) { return flatten(to, options.flatten, progress); });
  stages.warn(MapStage::FlattenTarget, result.target.flattening.warnings);

  result.boundaryTransfer = stages.run(MapStage::BoundaryTransfer,
    [&](const auto& progress)
    {
      result.pairing = pairParts(partLandmarkSets(from), partLandmarkSets(to), from.landmarkNames);
      return transferBoundaries(from, to, result.pairing, options.reference, progress);
    });
  stages.warn(MapStage::BoundaryTransfer, result.boundaryTransfer.warnings);
  result.cages = stages.run(MapStage::CageDeformation,
    [&](const auto& progress)
    {
      CageOptions cage = options.cage;
      cage.progress = progress;
      return deformByCages(from, to, result.pairing, cage);
    });
  stages.warn(MapStage::CageDeformation, result.cages.warnings);
  if (options.refine)
  {
    result.refinement = stages.run(MapStage::MapRefinement,
      [&](const auto& progress)
      {
        MapRefinementOptions refinement = options.refinement;
        refinement.progress = progress;
        return refineMaps(from, to, result.pairing, refinement);
      });
    stages.warn(MapStage::MapRefinement, result.refinement.warnings);
  }
  auto correspondence = stages.run(MapStage::CorrespondenceExtraction,
    [&](const auto& progress)
    {
      return extractCorrespondence(from, to, result.pairing,
        extractionOptions(options.outsideTolerance, from.landmarkNames, progress));
    });
  stages.warn(MapStage::CorrespondenceExtraction, correspondence.warnings);
  result.source.map = std::move(correspondence.sourceToTarget);
  result.target.map = std::move(correspondence.targetToSource);
  if (options.progress)
  {
    options.progress(1.0);
  }
  return result;
}

} // namespace densecorr
