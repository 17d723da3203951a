// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/FlattenParts.h"

#include "densecorr/Geometry.h"
#include "densecorr/Parallel.h"

namespace densecorr
{

namespace
{
std::vector<PartFlattening> flattenEach(
  const Points& position, const std::vector<PartIndex>& parts, const ABFOptions& options)
{
  std::vector<PartFlattening> results(parts.size());
  parallelForParts(
    static_cast<int>(parts.size()),
    [&](int p, const std::function<void(double)>& progress)
    {
      const Points partPosition = parts[p].gather(position);
      ABFOptions partOptions = options;
      partOptions.progress = progress;
      try
      {
        results[p].flat = flattenABF(partPosition, parts[p].triangles, partOptions);
      }
      catch (const Error& error)
      {
        throw Error("part " + std::to_string(p) + ": " + error.what());
      }
      results[p].distortion =
        measureDistortion(partPosition, parts[p].triangles, results[p].flat.uv);
    },
    options.progress);
  return results;
}
} // namespace

FlattenedParts flattenParts(const Points& position, const Triangles& triangles,
  const Indices& partOfTriangle, const ABFOptions& options)
{
  const auto partTriangles = trianglesOfParts(partOfTriangle, "flattener input");
  const auto parts = indexParts(triangles, static_cast<int>(position.rows()), partTriangles);
  FlattenedParts result;
  result.parts = flattenEach(position, parts, options);
  result.uv = Points2::Zero(position.rows(), 2);
  result.faceStretchL2 = Eigen::VectorXd::Zero(triangles.rows());
  result.faceStretchLinf = Eigen::VectorXd::Zero(triangles.rows());
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const auto& [flat, distortion] = result.parts[p];
    if (!flat.converged || flat.smallestAreaScale < protrusionAreaScale)
    {
      result.warnings.push_back("part " + std::to_string(p) + ": " + flat.note);
    }
    parts[p].scatter(flat.uv, result.uv);
    for (std::size_t t = 0; t < partTriangles[p].size(); ++t)
    {
      result.faceStretchL2[partTriangles[p][t]] =
        distortion.faceStretchL2[static_cast<Eigen::Index>(t)];
      result.faceStretchLinf[partTriangles[p][t]] =
        distortion.faceStretchLinf[static_cast<Eigen::Index>(t)];
    }
  }
  // Flips are judged on the result itself, so that the array tells what a viewer sees.
  result.flipped = Indices::Zero(triangles.rows());
  for (int f = 0; f < static_cast<int>(triangles.rows()); ++f)
  {
    result.flipped[f] = isFlipped(triangles, result.uv, f) ? 1 : 0;
  }
  return result;
}

void applyFlattening(const FlattenedParts& flattening, SegmentedMesh& mesh)
{
  const auto parts = static_cast<Eigen::Index>(flattening.parts.size());
  mesh.planar = flattening.uv;
  mesh.partStretchL2.resize(parts);
  mesh.partStretchLinf.resize(parts);
  for (Eigen::Index p = 0; p < parts; ++p)
  {
    mesh.partStretchL2[p] = flattening.parts[p].distortion.stretchL2;
    mesh.partStretchLinf[p] = flattening.parts[p].distortion.stretchLinf;
  }
}

} // namespace densecorr
