"""pvbatch: the map, then DC Attribute Transfer and DC Morph on its outputs,
as a ParaView pipeline: a label carried through the map and the sphere laid
onto the ellipsoid."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_session import load_plugin  # noqa: E402

load_plugin(globals())

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
failures = []

source = DCMeshReader(FileName=os.path.join(MESHES, "sphere.off"))
target = DCMeshReader(FileName=os.path.join(MESHES, "ellipsoid.off"))
job = DCDenseCorrespondence(Source=source, Target=target, LandmarkFileName=LANDMARKS)
labelled = Calculator(Input=source, ResultArrayName="Side", ResultArrayType="Int",
                      Function="coordsX > 0")
carried = DCAttributeTransfer(Mesh=labelled, Map=OutputPort(job, 1))
carried.ArrayNames = ["Side"]
morphed = DCMorph(Input=OutputPort(job, 0), Blend=1.0)
for proxy in (carried, morphed):
    proxy.UpdatePipeline()
    if proxy.GetClientSideObject().GetLastError():
        failures.append(proxy.GetClientSideObject().GetLastError())

result = servermanager.Fetch(carried)
side = result.GetPointData().GetArray("Side")
if side is None or side.GetNumberOfTuples() != result.GetNumberOfPoints():
    failures.append("no Side array carried onto the ellipsoid")
else:
    # Each ellipsoid point takes the label of the nearest corner of the
    # sphere triangle holding its image.
    sphere = servermanager.Fetch(labelled)
    labels = sphere.GetPointData().GetArray("Side")
    cells = result.GetPointData().GetArray("SourceCellId")
    weights = result.GetPointData().GetArray("SourceBarycentric")
    wrong = 0
    for i in range(result.GetNumberOfPoints()):
        w = weights.GetTuple3(i)
        corner = sphere.GetCell(int(cells.GetTuple1(i))).GetPointId(w.index(max(w)))
        wrong += side.GetValue(i) != labels.GetValue(corner)
    if wrong:
        failures.append("%d ellipsoid points got the wrong side" % wrong)
moved = servermanager.Fetch(morphed)
ellipsoid = servermanager.Fetch(target)
bounds, expected = moved.GetBounds(), ellipsoid.GetBounds()
if max(abs(a - b) for a, b in zip(bounds, expected)) > 0.02 * ellipsoid.GetLength():
    failures.append("the morphed sphere's bounds %s are not the ellipsoid's %s" % (bounds, expected))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("transfer and morph in ParaView: %d points carried, morph bounds %s"
      % (result.GetNumberOfPoints(), ["%.3f" % b for b in bounds]))
