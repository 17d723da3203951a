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

  /// Adds `texts` (but empty ones) to the job's warnings.
  void warn(MapStage stage, const std::vector<std::string>& texts)
  {
    for (const auto& text : texts)
    {
      if (text.empty())
      {
        continue;
      }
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

/// Stage 1 of both sides with the automatic slits (MapOptions::
/// automaticSlits): the slits that the source's flattening asks for, those
/// that either side cannot be cut with left out.
class SlitCutter
{
public:
  SlitCutter(const TriangleMesh& source, const TriangleMesh& target, const LandmarkFile& landmarks,
    const MapOptions& options, MapResult& result)
    : Source(source)
    , Target(target)
    , Landmarks(landmarks)
    , Options(options)
    , Result(result)
  {
  }

  /// The source cut with the slits that its flattening with the file's own
  /// paths asks for, or without, where they cannot be cut.
  Segmentation cutSource(const std::function<void(double)>& progress)
  {
    if (!this->Options.automaticSlits)
    {
      return this->cut(Side::Source, this->Landmarks, progress);
    }
    this->Unslit = this->cut(Side::Source, this->Landmarks, share(progress, 0.0, 0.2));
    this->Flattening = flatten(this->Unslit.mesh, this->Options.flatten, share(progress, 0.2, 0.9));
    this->Planned =
      automaticSlits(this->Unslit.mesh, this->Landmarks, this->Options.slits, &this->Unreached);
    if (this->Planned.empty())
    {
      // No slit can fail on the target, so the cut is not kept for that.
      return std::move(this->Unslit);
    }
    try
    {
      Segmentation slit = this->cut(
        Side::Source, withSlits(this->Landmarks, this->Planned), share(progress, 0.9, 1.0));
      this->Result.automaticSlits = this->Planned;
      return slit;
    }
    catch (const Error&)
    {
      this->Failed = true;
      return this->Unslit;
    }
  }

  /// The target cut with the source's slits; where a side cannot be cut
  /// with them all, both sides are cut again with those they can be.
  Segmentation cutTarget(const std::function<void(double)>& progress)
  {
    auto& slits = this->Result.automaticSlits;
    if (!this->Failed)
    {
      try
      {
        return this->cut(Side::Target, withSlits(this->Landmarks, slits), progress);
      }
      catch (const Error&)
      {
        if (slits.empty())
        {
          throw;
        }
      }
    }
    const auto cutBoth = [this](const LandmarkFile& file)
    {
      this->cut(Side::Source, file, {});
      this->cut(Side::Target, file, {});
    };
    slits = slitsThatCut(this->Landmarks, this->Planned, cutBoth, this->LeftOut);
    const LandmarkFile file = withSlits(this->Landmarks, slits);
    this->Result.source.segmentation =
      slits.empty() ? this->Unslit : this->cut(Side::Source, file, {});
    return this->cut(Side::Target, file, progress);
  }

  /// The source's flattening with the file's own paths, where it is that
  /// of the cut that the job goes on with.
  std::optional<FlattenedParts> reusableFlattening()
  {
    if (!this->Options.automaticSlits || !this->Result.automaticSlits.empty())
    {
      return std::nullopt;
    }
    return std::move(this->Flattening);
  }

  /// The slits added, and those left out.
  std::vector<std::string> warnings() const
  {
    std::vector<std::string> texts{describeSlits(this->Landmarks, this->Result.automaticSlits)};
    texts.insert(texts.end(), this->Unreached.begin(), this->Unreached.end());
    texts.insert(texts.end(), this->LeftOut.begin(), this->LeftOut.end());
    return texts;
  }

private:
  Segmentation cut(
    Side side, const LandmarkFile& file, const std::function<void(double)>& progress) const
  {
    return densecorr::cut(
      side == Side::Source ? this->Source : this->Target, file, side, this->Options.cut, progress);
  }

  const TriangleMesh& Source;
  const TriangleMesh& Target;
  const LandmarkFile& Landmarks;
  const MapOptions& Options;
  MapResult& Result;
  Segmentation Unslit;
  FlattenedParts Flattening;
  std::vector<AutomaticSlit> Planned;
  bool Failed = false;
  /// The shrunk landmarks no slit reaches, and the slits left out.
  std::vector<std::string> Unreached;
  std::vector<std::string> LeftOut;
};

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

namespace
{
/// Stages 1 and 2 of both sides.
void cutAndFlatten(const TriangleMesh& source, const TriangleMesh& target,
  const LandmarkFile& landmarks, const MapOptions& options, StageRunner& stages, MapResult& result)
{
  SlitCutter cutter(source, target, landmarks, options, result);
  result.source.segmentation = stages.run(
    MapStage::CutSource, [&](const auto& progress) { return cutter.cutSource(progress); });
  result.target.segmentation = stages.run(
    MapStage::CutTarget, [&](const auto& progress) { return cutter.cutTarget(progress); });
  stages.warn(MapStage::CutSource, result.source.segmentation.warnings);
  stages.warn(MapStage::CutSource, cutter.warnings());
  stages.warn(MapStage::CutTarget, result.target.segmentation.warnings);
  result.source.flattening = stages.run(MapStage::FlattenSource,
    [&](const auto& progress)
    {
      auto reused = cutter.reusableFlattening();
      return reused ? std::move(*reused)
                    : flatten(result.source.segmentation.mesh, options.flatten, progress);
    });
  stages.warn(MapStage::FlattenSource, result.source.flattening.warnings);
  result.target.flattening = stages.run(MapStage::FlattenTarget,
    [&](const auto& progress)
    { return flatten(result.target.segmentation.mesh, options.flatten, progress); });
  stages.warn(MapStage::FlattenTarget, result.target.flattening.warnings);
}
} // namespace

MapResult mapPair(const TriangleMesh& source, const TriangleMesh& target,
  const LandmarkFile& landmarks, const MapOptions& options)
{
  MapResult result;
  StageRunner stages(options.progress, result);
  SegmentedMesh& from = result.source.segmentation.mesh;
  SegmentedMesh& to = result.target.segmentation.mesh;
  cutAndFlatten(source, target, landmarks, options, stages, result);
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
