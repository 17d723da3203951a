"""pvbatch: the isopoint evaluator runs on a mapping from `densecorr suite`."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=globals())

# An identity mapping, written with VTK from a CGAL mesh.
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray  # noqa: E402

reader = DCMeshReader(FileName=os.path.join(os.environ["DENSECORR_CGAL_MESHES"], "eight.off"))
mesh = servermanager.Fetch(reader)
output = os.environ["DENSECORR_TEST_OUTPUT"]
for other, name in (("Target", "source_to_target"), ("Source", "target_to_source")):
    cells, weights, points = vtkIdTypeArray(), vtkDoubleArray(), vtkDoubleArray()
    cells.SetName(other + "CellId")
    weights.SetName(other + "Barycentric")
    weights.SetNumberOfComponents(3)
    points.SetName(other + "Point")
    points.SetNumberOfComponents(3)
    corner = {}
    ids = mesh.GetPolys().GetConnectivityArray()
    for i in range(ids.GetNumberOfValues()):
        corner[ids.GetValue(i)] = (i // 3, i % 3)
    for v in range(mesh.GetNumberOfPoints()):
        face, k = corner[v]
        cells.InsertNextValue(face)
        weights.InsertNextTuple3(*[1.0 if j == k else 0.0 for j in range(3)])
        points.InsertNextTuple3(*mesh.GetPoint(v))
    mesh.GetPointData().AddArray(cells)
    mesh.GetPointData().AddArray(weights)
    mesh.GetPointData().AddArray(points)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(output, "plugin_%s.vtp" % name))
    writer.SetInputData(mesh)
    writer.SetDataModeToBinary()
    writer.Write()
    for suffix in ("CellId", "Barycentric", "Point"):
        mesh.GetPointData().RemoveArray(other + suffix)

s2t = XMLPolyDataReader(FileName=[os.path.join(output, "plugin_source_to_target.vtp")])
t2s = XMLPolyDataReader(FileName=[os.path.join(output, "plugin_target_to_source.vtp")])
evaluator = DCIsopointEvaluator(SourceToTarget=s2t, TargetToSource=t2s)
evaluator.SeedVertex = 3
evaluator.NumberOfIsocurves = 5
evaluator.DistanceMethod = "Exact"
evaluator.UpdatePipeline()

isopoints = servermanager.Fetch(evaluator, idx=0)
failures = []
if isopoints.GetNumberOfPoints() < 20:
    failures.append("%d isopoints, expected more" % isopoints.GetNumberOfPoints())
error_max = isopoints.GetFieldData().GetArray("IsopointErrorMax").GetValue(0)
if error_max > 1e-12:
    failures.append("identity map: isopoint error %g, expected 0" % error_max)
if isopoints.GetPointData().GetArray("Isocurve").GetRange() != (0.0, 4.0):
    failures.append("Isocurve range %s" % (isopoints.GetPointData().GetArray("Isocurve").GetRange(),))
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("plugin evaluator: %d isopoints, max error %g" % (isopoints.GetNumberOfPoints(), error_max))
