// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MeshValidation_h
#define densecorr_MeshValidation_h

#include "densecorr/Mesh.h"

#include <array>
#include <string>
#include <vector>

namespace densecorr
{

/// What validateMesh() found. Counts are exact; `examples` keeps the first
/// few offenders of each kind (lowest ids) for messages.
///
/// Topology is that of the triangles whose corners are valid, distinct point
/// indices; the others are only counted (outOfRangeTriangles,
/// repeatedCornerTriangles).
struct MeshReport
{
  /// How many offenders of each kind `examples` keeps.
  static constexpr int maxExamples = 5;

  int points = 0;
  int triangles = 0;
  /// Points with a NaN or infinite coordinate.
  int nonFinitePoints = 0;
  /// Triangles with a corner index outside [0, points).
  int outOfRangeTriangles = 0;
  /// Triangles that name one point twice.
  int repeatedCornerTriangles = 0;
  /// Distinct corners, but twice the area at most 1e-12 times the squared
  /// bounding-box diagonal: below that the cross product is rounding noise.
  /// A warning: such triangles (marching cubes leaves them where it puts two
  /// points at one place) keep the topology, and the stages work on angles
  /// that they clamp away from 0 and pi.
  int degenerateTriangles = 0;
  /// Triangles with the same three points as a lower-numbered one, in any
  /// order or orientation.
  int duplicateTriangles = 0;
  /// Edges of more than two triangles.
  int nonManifoldEdges = 0;
  /// Edges of two triangles that traverse it in the same direction.
  int misorientedEdges = 0;
  /// Points whose triangles do not form one fan joined by edges of exactly
  /// two triangles (bowties, and the ends of non-manifold edges).
  int nonManifoldVertices = 0;
  /// Points used by no triangle (of those with valid, distinct corners).
  int unreferencedPoints = 0;
  /// Connected components of triangles sharing a point (a bowtie is one).
  int components = 0;
  /// Connected components of the graph of edges of one triangle: the
  /// boundary loops of a vertex-manifold mesh.
  int boundaryLoops = 0;
  /// V - E + F over the referenced points, the edges and the triangles.
  int eulerCharacteristic = 0;
  /// Sum of the components' genera, (2 C - B - chi) / 2; -1 unless the mesh
  /// is an oriented manifold (no out-of-range or repeated-corner triangle,
  /// no non-manifold edge or vertex, no misoriented edge).
  int genus = -1;

  struct Examples
  {
    std::vector<int> nonFinitePoints, outOfRangeTriangles, repeatedCornerTriangles,
      degenerateTriangles, duplicateTriangles, nonManifoldVertices, unreferencedPoints;
    /// Edges as (lower point, higher point).
    std::vector<std::array<int, 2>> nonManifoldEdges, misorientedEdges;
  } examples;

  /// Whether the pipeline can work with the mesh: at least one triangle,
  /// finite points, valid indices, no repeated-corner or duplicate triangle, edge-
  /// and vertex-manifold, consistently oriented. Unreferenced points and
  /// several components are allowed.
  bool usable() const;
  /// The problems that make the mesh unusable, one per line with examples;
  /// empty when usable().
  std::string errors() const;
  /// Counts and topology, then every problem and warning, one per line.
  std::string summary() const;
};

/// Checks mesh for what the pipeline needs, in O(#V + #F) time after
/// bucketing the edges by their lower point (no global sort, no maps).
MeshReport validateMesh(const TriangleMesh& mesh);

/// Throws densecorr::Error, whose message starts with meshName and lists the
/// problems with examples, unless validateMesh(mesh).usable().
///
/// Inputs:
///   mesh  the mesh to check
///   meshName  its name for messages, e.g. its file name
/// Returns the report, whose summary() carries the warnings (unreferenced
/// points, several components) for the caller to show.
MeshReport requireUsableMesh(const TriangleMesh& mesh, const std::string& meshName);

} // namespace densecorr

#endif
