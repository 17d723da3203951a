// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_HalfedgeTopology_h
#define densecorr_HalfedgeTopology_h

#include "densecorr/Mesh.h"

#include <vector>

namespace densecorr
{

/// Half-edge connectivity of an oriented, edge-manifold triangle list.
///
/// Half-edge h is corner h % 3 of triangle h / 3 and runs from that corner to
/// the next one, so faces need no storage beyond the triangle list. Building
/// throws densecorr::Error when an edge has more than two triangles or two
/// triangles that disagree on orientation.
class HalfedgeTopology
{
public:
  HalfedgeTopology() = default;
  /// triangles: #F by 3; vertexCount: #V (vertices may be unreferenced).
  HalfedgeTopology(const Triangles& triangles, int vertexCount);

  int vertexCount() const { return static_cast<int>(outgoingOfVertex_.size()); }
  int faceCount() const { return static_cast<int>(opposite_.size() / 3); }
  int halfedgeCount() const { return static_cast<int>(opposite_.size()); }

  static int face(int h) { return h / 3; }
  static int next(int h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static int prev(int h) { return h % 3 == 0 ? h + 2 : h - 1; }
  static int halfedge(int face, int corner) { return 3 * face + corner; }

  int tail(int h) const { return triangles_(h / 3, h % 3); }
  int head(int h) const { return triangles_(h / 3, (h % 3 + 1) % 3); }
  /// The vertex of h's face that is on neither end of h.
  int oppositeVertex(int h) const { return triangles_(h / 3, (h % 3 + 2) % 3); }
  /// The twin half-edge in the neighbouring face, or -1 on the boundary.
  int opposite(int h) const { return opposite_[h]; }
  bool isBoundary(int h) const { return opposite_[h] < 0; }

  /// An outgoing half-edge of v, or -1 when v is unreferenced. For a boundary
  /// vertex it is the one whose opposite is missing, so that rotating with
  /// nextOutgoing() visits every face of the fan.
  int outgoing(int v) const { return outgoingOfVertex_[v]; }
  /// The next outgoing half-edge counter-clockwise around tail(h), or -1 when
  /// the boundary is reached.
  int nextOutgoing(int h) const { return opposite_[prev(h)]; }
  bool isBoundaryVertex(int v) const
  {
    return outgoingOfVertex_[v] >= 0 && opposite_[outgoingOfVertex_[v]] < 0;
  }

  /// The half-edge from `from` to `to`, or -1 when there is none.
  int findHalfedge(int from, int to) const;

  /// Calls fn(h) for each outgoing half-edge of v, counter-clockwise.
  template <typename Fn>
  void forEachOutgoing(int v, Fn&& fn) const
  {
    const int first = outgoingOfVertex_[v];
    if (first < 0)
    {
      return;
    }
    int h = first;
    do
    {
      fn(h);
      h = nextOutgoing(h);
    } while (h >= 0 && h != first);
  }

  /// Number of triangles in the fan around v reached by rotation; less than
  /// the number of triangles using v means v is a non-manifold vertex.
  int fanSize(int v) const;

  /// Labels the triangles by edge-connected component, 0, 1, ... in order of
  /// their first triangle; returns the number of components.
  int labelComponents(Indices& componentOfFace) const;

  const Triangles& triangles() const { return triangles_; }

private:
  Triangles triangles_;
  std::vector<int> opposite_;
  std::vector<int> outgoingOfVertex_;
};

/// Each vertex's neighbours (the other corners of its triangles), sorted;
/// for any triangle list, manifold or not.
std::vector<std::vector<int>> vertexNeighbours(const Triangles& F, int vertexCount);

} // namespace densecorr

#endif
