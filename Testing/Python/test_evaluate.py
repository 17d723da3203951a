"""The isopoint evaluator from Python: an identity map has no error."""
import os
import unittest

import densecorr
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
import numpy

MESHES = os.environ["DENSECORR_CGAL_MESHES"]


def identity_mapping(mesh, other):
    """mesh with the FORMATS.md map arrays of its identity map onto itself."""
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    cells = numpy.full(mesh.GetNumberOfPoints(), -1, dtype=numpy.int64)
    weights = numpy.zeros((mesh.GetNumberOfPoints(), 3))
    for f, corners in enumerate(triangles):
        for k, v in enumerate(corners):
            cells[v] = f
            weights[v] = numpy.eye(3)[k]
    mapped = type(mesh)()
    mapped.DeepCopy(mesh)
    arrays = [(numpy_to_vtkIdTypeArray(cells, deep=1), "CellId"),
              (numpy_to_vtk(weights, deep=1), "Barycentric"),
              (numpy_to_vtk(vtk_to_numpy(mesh.GetPoints().GetData()).astype(float), deep=1),
               "Point")]
    for array, suffix in arrays:
        array.SetName(other + suffix)
        mapped.GetPointData().AddArray(array)
    return mapped


class EvaluateTest(unittest.TestCase):
    def test_identity_map_has_zero_isopoint_error(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "eight.off"))
        evaluator = densecorr.vtkDCIsopointEvaluator()
        evaluator.SetInputData(0, identity_mapping(mesh, "Target"))
        evaluator.SetInputData(1, identity_mapping(mesh, "Source"))
        evaluator.SetSeedVertex(5)
        evaluator.SetNumberOfIsocurves(4)
        evaluator.Update()
        self.assertEqual(evaluator.GetLastError(), "")
        isopoints = evaluator.GetOutput(0)
        self.assertGreater(isopoints.GetNumberOfPoints(), 20)
        errors = vtk_to_numpy(isopoints.GetPointData().GetArray("IsopointError"))
        self.assertLess(float(errors.max()), 1e-12)
        curves = vtk_to_numpy(isopoints.GetPointData().GetArray("Isocurve"))
        self.assertEqual(sorted(set(curves.tolist())), [0, 1, 2, 3])
        self.assertIn("NumberOfIsocurves: 4", str(evaluator))

    def test_missing_arrays_raise_in_last_error(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "eight.off"))
        evaluator = densecorr.vtkDCIsopointEvaluator()
        evaluator.SetInputData(0, mesh)
        evaluator.SetInputData(1, mesh)
        evaluator.GlobalWarningDisplayOff()
        evaluator.Update()
        self.assertIn("TargetCellId", evaluator.GetLastError())


if __name__ == "__main__":
    unittest.main()
