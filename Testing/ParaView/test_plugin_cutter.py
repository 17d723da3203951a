"""pvbatch: the DenseCorrespondence plugin loads and its path cutter runs."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=globals())

reader = DCMeshReader(FileName=os.path.join(os.environ["DENSECORR_CGAL_MESHES"], "sphere.off"))
cutter = DCPathCutter(Input=reader)
cutter.LandmarkFileName = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere.landmarks.json")
cutter.Side = "Source"
cutter.GeodesicMethod = "Smooth"
cutter.UpdatePipeline()

segmented = servermanager.Fetch(cutter, idx=0)
paths = servermanager.Fetch(cutter, idx=1)
part_range = segmented.GetCellData().GetArray("PartId").GetRange()
failures = []
if part_range != (0.0, 1.0):
    failures.append("PartId range %s, expected (0, 1)" % (part_range,))
if paths.GetNumberOfCells() != 5:
    failures.append("%d path segments, expected 5" % paths.GetNumberOfCells())
if segmented.GetNumberOfPoints() <= 162:
    failures.append("the cut added no points")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("plugin cutter: %d points, parts %s, %d segments"
      % (segmented.GetNumberOfPoints(), part_range, paths.GetNumberOfCells()))
