// SPDX-License-Identifier: GPL-3.0-or-later
// The stage parameters as command-line options, spelled alike in every
// command that takes them (map, cut, flatten): the filter property's name in
// lower case with dashes (MaximumIterations: --maximum-iterations), enum
// values likewise (EDGE_DIJKSTRA: edge-dijkstra), booleans as --name and,
// where the default is on, --no-name. Defaults and ranges are the filters'.
#ifndef densecorr_app_StageOptions_h
#define densecorr_app_StageOptions_h

#include "CommandLine.h"

#include <set>
#include <string>

class vtkDCABFFlattener;
class vtkDCPathCutter;

// The options' help, string literals for the commands' usage texts.
#define DENSECORR_CUT_OPTIONS_HELP                                                                 \
  "cut options (vtkDCPathCutter):\n"                                                               \
  "  --geodesic-method smooth|edge-dijkstra\n"                                                     \
  "                         smooth geodesics across triangles (default) or shortest\n"             \
  "                         paths along edges\n"                                                   \
  "  --allow-non-disk-parts keep parts that are not disks, with a warning\n"                       \
  "  --fill-holes, --no-fill-holes\n"                                                              \
  "                         close the meshes' holes (boundary loops) first (default):\n"           \
  "                         all when the file has closed paths, all but the longest\n"             \
  "                         when it has none; or leave them\n"                                     \
  "  --snap X               barycentric distance in [0, 0.3] below which a landmark\n"             \
  "                         reuses a vertex or an edge (default 0.001)\n"
#define DENSECORR_SLIT_OPTIONS_HELP                                                                \
  "  --automatic-slits, --no-automatic-slits\n"                                                    \
  "                         cut open paths (slits) to the interior landmarks that the\n"           \
  "                         source's flattening shrinks to nothing: tips of legs, tails,\n"        \
  "                         horns, fingers (default), or not; report.json lists them\n"
#define DENSECORR_FLATTEN_OPTIONS_HELP                                                             \
  "flatten options (vtkDCABFFlattener):\n"                                                         \
  "  --maximum-iterations N Newton iterations of ABF++ at most, 0 to 1000 (default\n"              \
  "                         20); with 0 the initial angles are reconstructed, or\n"                \
  "                         LSCM where that stretches less\n"                                      \
  "  --minimum-angle DEG    smallest optimal angle ABF++ aims at, 0 to 60 (default 1)\n"           \
  "  --maximum-angle DEG    largest optimal angle, 60 to 180 (default 179)\n"
#define DENSECORR_ALIGN_OPTIONS_HELP                                                               \
  "align options (vtkDCBoundaryTransfer, vtkDCCageDeformer, vtkDCMapRefiner):\n"                   \
  "  --reference lower-distortion|source|target\n"                                                 \
  "                         which flattening of each pair of parts gives the\n"                    \
  "                         boundary (default lower-distortion)\n"                                 \
  "  --maximum-steps N      most steps of the cage deformation per part, 1 to\n"                   \
  "                         1000000 (default 2000)\n"                                              \
  "  --refine, --no-refine  lower each part's isometric distortion after the cage,\n"              \
  "                         fold-free, boundaries and landmarks fixed; or not\n"                   \
  "                         (default: not)\n"                                                      \
  "  --refinement-maximum-iterations N\n"                                                          \
  "                         Newton steps per part, 1 to 1000 (default 20)\n"                       \
  "  --refinement-relative-decrease X\n"                                                           \
  "                         stop a part once a step removes less than this fraction\n"             \
  "                         of its energy above an isometry's, 0 to 1 (default 0.01)\n"            \
  "correspondence options (vtkDCCorrespondenceExtractor):\n"                                       \
  "  --outside-tolerance X|off\n"                                                                  \
  "                         fail when an interior point falls more than X (relative\n"             \
  "                         to its part's planar diagonal) outside its partner part;\n"            \
  "                         off (default): such points, which only a reported fold\n"              \
  "                         leaves, map to the closest triangle\n"

namespace densecorr::app
{

/// vtkDCPathCutter's parameters (Side and LandmarkFileName aside).
struct CutOptions
{
  int geodesicMethod;
  bool allowNonDiskParts;
  bool fillHoles;
  double snap;
  /// The whole job's only (map, batch): vtkDCDenseCorrespondence's.
  bool automaticSlits;

  static const std::set<std::string> options;
  static const std::set<std::string> flags;
  /// The flags of the whole job's cut (jobs that run the composite).
  static const std::set<std::string> jobFlags;
  /// Reads them from `line`; throws UsageError naming the option at fault.
  explicit CutOptions(const CommandLine& line);
  void applyTo(vtkDCPathCutter* cutter) const;
};

/// vtkDCABFFlattener's parameters.
struct FlattenOptions
{
  int maximumIterations;
  double minimumAngle;
  double maximumAngle;

  static const std::set<std::string> options;
  explicit FlattenOptions(const CommandLine& line);
  void applyTo(vtkDCABFFlattener* flattener) const;
};

/// The alignment's and the extraction's parameters (vtkDCBoundaryTransfer,
/// vtkDCCageDeformer, vtkDCMapRefiner, vtkDCCorrespondenceExtractor), as
/// `densecorr map` takes them.
struct AlignOptions
{
  int reference;
  int maximumSteps;
  bool refine;
  int refinementMaximumIterations;
  double refinementRelativeDecrease;
  /// VTK_DOUBLE_MAX, the composite's default, is off.
  double outsideTolerance;

  static const std::set<std::string> options;
  static const std::set<std::string> flags;
  explicit AlignOptions(const CommandLine& line);
};

/// The union of sets, for CommandLine's constructor.
std::set<std::string> join(std::initializer_list<std::set<std::string>> sets);

} // namespace densecorr::app

#endif
