// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PartBoundary.h"

#include "densecorr/DiskTopology.h"

#include <algorithm>

namespace densecorr
{

int PartBoundary::arcEnd(int start) const
{
  int position = next(start);
  while (landmark[position] < 0)
  {
    position = next(position);
  }
  return position;
}

int PartBoundary::findArc(int a, int b) const
{
  for (int position = 0; position < size(); ++position)
  {
    if (landmark[position] == a && landmark[arcEnd(position)] == b)
    {
      return position;
    }
  }
  return -1;
}

PartBoundary partBoundary(const Points& V, const Triangles& F, const Indices& landmarkOfVertex)
{
  PartBoundary boundary;
  boundary.loop = diskBoundaryLoop(F, static_cast<int>(V.rows()));
  const int size = boundary.size();
  boundary.landmark.resize(size);
  boundary.edgeLength.resize(size);
  int first = -1;
  for (int i = 0; i < size; ++i)
  {
    boundary.landmark[i] = landmarkOfVertex[boundary.loop[i]];
    boundary.edgeLength[i] =
      (V.row(boundary.loop[(i + 1) % size]) - V.row(boundary.loop[i])).norm();
    if (first < 0 && boundary.landmark[i] >= 0)
    {
      first = i;
    }
  }
  if (first < 0)
  {
    throw Error("no landmark lies on the part's boundary, so nothing ties it to its partner's: "
                "put at least one landmark on the boundary (or on a closed path)");
  }
  boundary.arcStart.resize(size);
  boundary.ratio.resize(size);
  for (int start = first;;)
  {
    const int end = boundary.arcEnd(start);
    double length = 0.0;
    // An arc may run all the way round, from a single landmark back to it.
    int i = start;
    do
    {
      length += boundary.edgeLength[i];
      i = boundary.next(i);
    } while (i != end);
    double along = 0.0;
    i = start;
    do
    {
      boundary.arcStart[i] = start;
      boundary.ratio[i] = length > 0.0 ? along / length : 0.0;
      along += boundary.edgeLength[i];
      i = boundary.next(i);
    } while (i != end);
    start = end;
    if (start == first)
    {
      break;
    }
  }
  return boundary;
}

BoundaryPoint pointAtRatio(const PartBoundary& boundary, int arcStart, double ratio)
{
  const int end = boundary.arcEnd(arcStart);
  // Do-while: an arc may run all the way round, from a single landmark back
  // to it, where end == arcStart.
  double length = 0.0;
  int i = arcStart;
  do
  {
    length += boundary.edgeLength[i];
    i = boundary.next(i);
  } while (i != end);
  const double wanted = std::clamp(ratio, 0.0, 1.0) * length;
  double along = 0.0;
  i = arcStart;
  do
  {
    if (along + boundary.edgeLength[i] > wanted && boundary.edgeLength[i] > 0.0)
    {
      return {i, (wanted - along) / boundary.edgeLength[i]};
    }
    along += boundary.edgeLength[i];
    i = boundary.next(i);
  } while (i != end);
  // The very end of the arc: its final landmark.
  return {end, 0.0};
}

} // namespace densecorr
