"""pvbatch: densecorr's Python API (densecorr.map and the result's numpy
arrays, report, transfer and morph) runs in ParaView's Python as it does in
/usr/bin/python3, with the same map."""
import os
import sys

from plugin_session import require_package

require_package()
import densecorr  # noqa: E402
import numpy

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
SPHERE, ELLIPSOID = (os.path.join(MESHES, name) for name in ("sphere.off", "ellipsoid.off"))

result = densecorr.map(SPHERE, ELLIPSOID, LANDMARKS)
failures = []
forward = result.source_to_target
if forward.points.shape != (162, 3) or abs(forward.barycentric.sum(axis=1) - 1).max() > 1e-9:
    failures.append("the forward map's arrays are not (162, 3) weights summing to 1")
if len(result.report["parts"]) != 2 or result.report["flipped_triangles"]["source"] != 0:
    failures.append("the report has not the two unfolded parts: %s" % result.report["parts"])
_, _, job = densecorr.map_pair(densecorr.read_mesh(SPHERE), densecorr.read_mesh(ELLIPSOID),
                               LANDMARKS)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

same = vtk_to_numpy(job.GetSourceOutput().GetPointData().GetArray("TargetPoint"))
if not numpy.array_equal(same, forward.points):
    failures.append("densecorr.map and densecorr.map_pair differ in pvbatch")
height = result.transfer({"height": numpy.linspace(0.0, 1.0, 162)})["height"]
if height.shape != (result.target_to_source.points.shape[0],) or not 0 <= height.min():
    failures.append("transfer gives no height per ellipsoid point")
if result.morph(1.0).GetNumberOfPoints() != 162:
    failures.append("morph gives no sphere-sized mesh")
for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)
