"""The Python package: reading meshes and cutting them, errors as exceptions."""
import os
import unittest

import densecorr
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
TESTING_DATA = os.environ["DENSECORR_TESTING_DATA"]
SPHERE_LANDMARKS = os.path.join(TESTING_DATA, "sphere.landmarks.json")


class CutTest(unittest.TestCase):
    def test_sphere_is_cut_into_two_disks(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        segmented, paths = densecorr.cut(mesh, SPHERE_LANDMARKS, side="source")
        parts = vtk_to_numpy(segmented.GetCellData().GetArray("PartId"))
        self.assertEqual(sorted(set(parts.tolist())), [0, 1])
        original = vtk_to_numpy(segmented.GetPointData().GetArray("OriginalPointId"))
        self.assertEqual(original[: mesh.GetNumberOfPoints()].tolist(),
                         list(range(mesh.GetNumberOfPoints())))
        self.assertEqual(paths.GetNumberOfCells(), 5)
        lengths = vtk_to_numpy(paths.GetCellData().GetArray("Length"))
        self.assertAlmostEqual(float(lengths.sum()), 3.14159, delta=0.1)

    def test_holes_are_closed_unless_kept(self):
        # The sphere with the fan round one vertex taken out: a hole away
        # from the landmarks and their path.
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        holed = vtkPolyData()
        holed.SetPoints(mesh.GetPoints())
        kept = vtkCellArray()
        for c in range(mesh.GetNumberOfCells()):
            ids = [mesh.GetCell(c).GetPointId(k) for k in range(3)]
            if 40 not in ids:
                kept.InsertNextCell(3, ids)
        holed.SetPolys(kept)
        segmented, _ = densecorr.cut(holed, SPHERE_LANDMARKS, side="source")
        holes = vtk_to_numpy(segmented.GetFieldData().GetArray("FilledHoleEdges"))
        self.assertEqual(holes.tolist(), [6])  # the vertex's six neighbours
        parts = vtk_to_numpy(segmented.GetCellData().GetArray("PartId"))
        self.assertEqual(sorted(set(parts.tolist())), [0, 1])
        with self.assertRaises(RuntimeError) as raised:
            densecorr.cut(holed, SPHERE_LANDMARKS, side="source", fill_holes=False)
        self.assertIn("not a topological disk", str(raised.exception))

    def test_errors_name_the_landmark(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        bad = os.path.join(os.environ["DENSECORR_TEST_OUTPUT"], "bad.landmarks.json")
        with open(bad, "w") as f:
            f.write('{"format": "densecorr-landmarks", "version": 1, "landmarks": ['
                    '{"name": "tip", "source": {"vertex": 100000}, "target": {"vertex": 0}}]}')
        with self.assertRaises(RuntimeError) as raised:
            densecorr.cut(mesh, bad)
        self.assertIn("tip", str(raised.exception))

    def test_missing_mesh_is_reported(self):
        with self.assertRaises(RuntimeError) as raised:
            densecorr.read_mesh("/nonexistent/mesh.off")
        self.assertIn("/nonexistent/mesh.off", str(raised.exception))

    def test_filters_are_vtk_algorithms(self):
        cutter = densecorr.vtkDCPathCutter()
        self.assertTrue(cutter.IsA("vtkPolyDataAlgorithm"))
        self.assertEqual(cutter.GetGeodesicMethod(), densecorr.vtkDCPathCutter.SMOOTH)
        self.assertIn("Snap", str(cutter))


if __name__ == "__main__":
    unittest.main()
