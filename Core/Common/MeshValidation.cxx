// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MeshValidation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <ostream>
#include <sstream>
#include <tuple>
#include <utility>

namespace densecorr
{

namespace
{
// Twice a triangle's area below this times the squared bounding-box diagonal
// is within rounding noise of the cross product at the mesh's scale.
constexpr double degenerateAreaFactor = 1e-12;

void note(int& count, std::vector<int>& examples, int id)
{
  ++count;
  if (static_cast<int>(examples.size()) < MeshReport::maxExamples)
  {
    examples.push_back(id);
  }
}

void noteEdge(int& count, std::vector<std::array<int, 2>>& examples, int lo, int hi)
{
  ++count;
  if (static_cast<int>(examples.size()) < MeshReport::maxExamples)
  {
    examples.push_back({lo, hi});
  }
}

/// Disjoint sets over 0..n-1, with path halving.
class UnionFind
{
public:
  explicit UnionFind(int n)
    : parent_(n)
  {
    for (int i = 0; i < n; ++i)
    {
      parent_[i] = i;
    }
  }

  int find(int i)
  {
    while (parent_[i] != i)
    {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent_[std::max(a, b)] = std::min(a, b);
    }
  }

  /// How many distinct sets the elements with member[i] set fall into.
  int countSets(const std::vector<char>& member)
  {
    int count = 0;
    for (int i = 0; i < static_cast<int>(parent_.size()); ++i)
    {
      count += member[i] && find(i) == i;
    }
    return count;
  }

private:
  std::vector<int> parent_;
};

/// Items grouped by an integer key in [0, keyCount) by counting sort: items of
/// key k are order[start[k] .. start[k+1]).
struct Buckets
{
  std::vector<int> start;
  std::vector<int> order;

  /// Calls fn(k, begin, end) with the iterators of each key's items.
  template <typename Fn>
  void forEach(Fn&& fn)
  {
    for (int k = 0; k + 1 < static_cast<int>(start.size()); ++k)
    {
      fn(k, order.begin() + start[k], order.begin() + start[k + 1]);
    }
  }
};

/// Buckets items 0..items-1 by key(i); items whose key is -1 are left out.
/// Computing the key twice costs less than the memory to keep it.
template <typename Key>
Buckets bucketByKey(int items, int keyCount, Key key)
{
  Buckets buckets;
  buckets.start.assign(keyCount + 1, 0);
  for (int i = 0; i < items; ++i)
  {
    const int k = key(i);
    if (k >= 0)
    {
      ++buckets.start[k + 1];
    }
  }
  for (int k = 0; k < keyCount; ++k)
  {
    buckets.start[k + 1] += buckets.start[k];
  }
  buckets.order.resize(buckets.start[keyCount]);
  std::vector<int> fill(buckets.start.begin(), buckets.start.end() - 1);
  for (int i = 0; i < items; ++i)
  {
    const int k = key(i);
    if (k >= 0)
    {
      buckets.order[fill[k]++] = i;
    }
  }
  return buckets;
}

/// The mesh and which of its triangles take part in the topology.
struct Context
{
  const TriangleMesh& mesh;
  /// Triangles whose corners are valid, distinct point indices.
  std::vector<char> topological;

  int corner(int h) const { return mesh.triangles(h / 3, h % 3); }
  int tail(int h) const { return corner(h); }
  int head(int h) const { return mesh.triangles(h / 3, (h % 3 + 1) % 3); }
  /// The corner (3 t + k) of half-edge h's triangle at point v, one of its ends.
  int cornerAt(int h, int v) const { return tail(h) == v ? h : 3 * (h / 3) + (h % 3 + 1) % 3; }
};

void checkPoints(const TriangleMesh& mesh, MeshReport& report)
{
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (!mesh.points.row(v).allFinite())
    {
      note(report.nonFinitePoints, report.examples.nonFinitePoints, v);
    }
  }
}

double squaredScale(const TriangleMesh& mesh)
{
  Eigen::RowVector3d low = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector3d high = -low;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (mesh.points.row(v).allFinite())
    {
      low = low.cwiseMin(mesh.points.row(v));
      high = high.cwiseMax(mesh.points.row(v));
    }
  }
  return mesh.vertexCount() > 0 && low.allFinite() ? (high - low).squaredNorm() : 0.0;
}

Context classifyTriangles(const TriangleMesh& mesh, MeshReport& report)
{
  Context context{mesh, std::vector<char>(mesh.triangleCount(), 0)};
  const double minDoubleArea = degenerateAreaFactor * squaredScale(mesh);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const Eigen::Vector3i c = mesh.triangles.row(t).transpose();
    if (c.minCoeff() < 0 || c.maxCoeff() >= mesh.vertexCount())
    {
      note(report.outOfRangeTriangles, report.examples.outOfRangeTriangles, t);
      continue;
    }
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0])
    {
      note(report.repeatedCornerTriangles, report.examples.repeatedCornerTriangles, t);
      continue;
    }
    context.topological[t] = 1;
    const Eigen::Vector3d a = mesh.points.row(c[0]).transpose();
    const Eigen::Vector3d ab = mesh.points.row(c[1]).transpose() - a;
    const Eigen::Vector3d ac = mesh.points.row(c[2]).transpose() - a;
    if (ab.cross(ac).norm() <= minDoubleArea)
    {
      note(report.degenerateTriangles, report.examples.degenerateTriangles, t);
    }
  }
  return context;
}

void findDuplicates(const Context& context, MeshReport& report)
{
  const TriangleMesh& mesh = context.mesh;
  const auto sorted = [&](int t)
  {
    std::array<int, 3> c = {mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2)};
    std::sort(c.begin(), c.end());
    return c;
  };
  Buckets buckets = bucketByKey(mesh.triangleCount(), mesh.vertexCount(),
    [&](int t) { return context.topological[t] ? sorted(t)[0] : -1; });
  std::vector<char> duplicate(mesh.triangleCount(), 0);
  const auto key = [&](int t) { return std::make_pair(sorted(t), t); };
  buckets.forEach(
    [&](int, auto begin, auto end)
    {
      std::sort(begin, end, [&](int s, int t) { return key(s) < key(t); });
      for (auto it = begin; it != end && it + 1 != end; ++it)
      {
        duplicate[*(it + 1)] = sorted(*it) == sorted(*(it + 1));
      }
    });
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    if (duplicate[t])
    {
      note(report.duplicateTriangles, report.examples.duplicateTriangles, t);
    }
  }
}

/// What the edge pass hands on to the later passes.
struct EdgeFacts
{
  int edges = 0;
  /// Joined when two triangles share an edge: corners around one point.
  UnionFind corners;
  /// Joined along edges of one triangle.
  UnionFind boundary;
  std::vector<char> onBoundary;
};

/// Files the edge (lo, hi), run along by the half-edges [first, last).
template <typename Iterator>
void classifyEdge(const Context& context, int lo, int hi, Iterator first, Iterator last,
  EdgeFacts& facts, MeshReport& report)
{
  ++facts.edges;
  const auto sharing = last - first;
  if (sharing == 1)
  {
    facts.boundary.unite(lo, hi);
    facts.onBoundary[lo] = facts.onBoundary[hi] = 1;
  }
  else if (sharing == 2)
  {
    const int g = *first;
    const int h = *(first + 1);
    if (context.tail(g) == context.tail(h))
    {
      noteEdge(report.misorientedEdges, report.examples.misorientedEdges, lo, hi);
    }
    facts.corners.unite(context.cornerAt(g, lo), context.cornerAt(h, lo));
    facts.corners.unite(context.cornerAt(g, hi), context.cornerAt(h, hi));
  }
  else
  {
    noteEdge(report.nonManifoldEdges, report.examples.nonManifoldEdges, lo, hi);
  }
}

/// Visits every undirected edge once, as the half-edges that run along it:
/// bucketed by their lower end, then sorted by the higher one.
EdgeFacts analyseEdges(const Context& context, MeshReport& report)
{
  const TriangleMesh& mesh = context.mesh;
  const int halfedges = 3 * mesh.triangleCount();
  Buckets buckets = bucketByKey(halfedges, mesh.vertexCount(),
    [&](int h)
    { return context.topological[h / 3] ? std::min(context.tail(h), context.head(h)) : -1; });
  EdgeFacts facts{0, UnionFind(halfedges), UnionFind(mesh.vertexCount()),
    std::vector<char>(mesh.vertexCount(), 0)};
  const auto highEnd = [&](int h) { return std::max(context.tail(h), context.head(h)); };
  buckets.forEach(
    [&](int lo, auto begin, auto end)
    {
      std::sort(begin, end,
        [&](int g, int h)
        { return std::make_pair(highEnd(g), g) < std::make_pair(highEnd(h), h); });
      for (auto first = begin; first != end;)
      {
        const int hi = highEnd(*first);
        auto last = first;
        while (last != end && highEnd(*last) == hi)
        {
          ++last;
        }
        classifyEdge(context, lo, hi, first, last, facts, report);
        first = last;
      }
    });
  return facts;
}

/// Finds the points whose corners fall into more than one fan, and those
/// used by no triangle; returns which points are referenced.
std::vector<char> analysePoints(const Context& context, UnionFind& corners, MeshReport& report)
{
  const TriangleMesh& mesh = context.mesh;
  std::vector<int> fan(mesh.vertexCount(), -1);
  std::vector<char> split(mesh.vertexCount(), 0);
  for (int c = 0; c < 3 * mesh.triangleCount(); ++c)
  {
    if (context.topological[c / 3])
    {
      const int v = context.corner(c);
      const int root = corners.find(c);
      split[v] |= fan[v] >= 0 && fan[v] != root;
      fan[v] = root;
    }
  }
  std::vector<char> referenced(mesh.vertexCount(), 0);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    referenced[v] = fan[v] >= 0;
    if (split[v])
    {
      note(report.nonManifoldVertices, report.examples.nonManifoldVertices, v);
    }
    if (!referenced[v])
    {
      note(report.unreferencedPoints, report.examples.unreferencedPoints, v);
    }
  }
  return referenced;
}

int countComponents(const Context& context, const std::vector<char>& referenced)
{
  UnionFind points(context.mesh.vertexCount());
  for (int t = 0; t < context.mesh.triangleCount(); ++t)
  {
    if (context.topological[t])
    {
      points.unite(context.mesh.triangles(t, 0), context.mesh.triangles(t, 1));
      points.unite(context.mesh.triangles(t, 0), context.mesh.triangles(t, 2));
    }
  }
  return points.countSets(referenced);
}

void computeTopology(const Context& context, EdgeFacts& facts, MeshReport& report)
{
  const std::vector<char> referenced = analysePoints(context, facts.corners, report);
  report.components = countComponents(context, referenced);
  report.boundaryLoops = facts.boundary.countSets(facts.onBoundary);
  const int faces =
    static_cast<int>(std::count(context.topological.begin(), context.topological.end(), char(1)));
  report.eulerCharacteristic = (report.points - report.unreferencedPoints) - facts.edges + faces;
  const bool orientedManifold = faces == report.triangles && report.nonManifoldEdges == 0 &&
    report.nonManifoldVertices == 0 && report.misorientedEdges == 0;
  report.genus = orientedManifold
    ? (2 * report.components - report.boundaryLoops - report.eulerCharacteristic) / 2
    : -1;
}

template <typename Id>
std::string idText(const Id& id)
{
  return std::to_string(id);
}

template <>
std::string idText(const std::array<int, 2>& edge)
{
  return "(" + std::to_string(edge[0]) + ", " + std::to_string(edge[1]) + ")";
}

/// One line "what: count (first: ids)", or nothing when count is 0.
template <typename Id>
void problemLine(std::ostream& out, const char* what, int count, const std::vector<Id>& examples,
  const char* prefix)
{
  if (count == 0)
  {
    return;
  }
  out << prefix << what << ": " << count << " (first: ";
  for (std::size_t i = 0; i < examples.size(); ++i)
  {
    out << (i ? ", " : "") << idText(examples[i]);
  }
  out << ")\n";
}
} // namespace

bool MeshReport::usable() const
{
  return errors().empty();
}

std::string MeshReport::errors() const
{
  std::ostringstream out;
  if (triangles == 0)
  {
    out << "no triangles\n";
  }
  else if (degenerateTriangles == triangles)
  {
    // A few flat triangles are a warning; a mesh of nothing else has no
    // surface to flatten (its solves were singular).
    out << "every triangle has zero area (its points are collinear or coincide)\n";
  }
  const char* none = "";
  problemLine(
    out, "points with non-finite coordinates", nonFinitePoints, examples.nonFinitePoints, none);
  problemLine(out, "triangles with corner indices out of range", outOfRangeTriangles,
    examples.outOfRangeTriangles, none);
  problemLine(out, "triangles with a repeated corner", repeatedCornerTriangles,
    examples.repeatedCornerTriangles, none);
  problemLine(out, "duplicate triangles", duplicateTriangles, examples.duplicateTriangles, none);
  problemLine(out, "non-manifold edges", nonManifoldEdges, examples.nonManifoldEdges, none);
  problemLine(out, "misoriented edges", misorientedEdges, examples.misorientedEdges, none);
  problemLine(
    out, "non-manifold vertices", nonManifoldVertices, examples.nonManifoldVertices, none);
  return out.str();
}

std::string MeshReport::summary() const
{
  std::ostringstream out;
  out << points << " points, " << triangles << " triangles, " << components << " components, "
      << boundaryLoops << " boundary loops, Euler characteristic " << eulerCharacteristic
      << ", genus ";
  if (genus >= 0)
  {
    out << genus << "\n";
  }
  else
  {
    out << "undefined (not an oriented manifold)\n";
  }
  out << errors();
  problemLine(
    out, "unreferenced points", unreferencedPoints, examples.unreferencedPoints, "warning: ");
  problemLine(
    out, "degenerate triangles", degenerateTriangles, examples.degenerateTriangles, "warning: ");
  if (components > 1)
  {
    out << "warning: " << components << " connected components\n";
  }
  return out.str();
}

MeshReport validateMesh(const TriangleMesh& mesh)
{
  MeshReport report;
  report.points = mesh.vertexCount();
  report.triangles = mesh.triangleCount();
  checkPoints(mesh, report);
  const Context context = classifyTriangles(mesh, report);
  findDuplicates(context, report);
  EdgeFacts facts = analyseEdges(context, report);
  computeTopology(context, facts, report);
  return report;
}

MeshReport requireUsableMesh(const TriangleMesh& mesh, const std::string& meshName)
{
  MeshReport report = validateMesh(mesh);
  const std::string errors = report.errors();
  if (!errors.empty())
  {
    std::string indented;
    std::istringstream lines(errors);
    for (std::string line; std::getline(lines, line);)
    {
      indented += "\n  " + line;
    }
    throw Error(meshName + ": the mesh cannot be used:" + indented);
  }
  return report;
}

} // namespace densecorr
