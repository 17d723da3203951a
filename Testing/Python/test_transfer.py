"""densecorr.transfer and densecorr.morph on the sphere -> ellipsoid map: a
label and a field carried through the map, the morph laying the sphere onto
the ellipsoid (the ellipsoid is the sphere scaled 0.4 x 0.6 x 1)."""
import os
import unittest

import densecorr
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_INT

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
OUTPUT = os.environ["DENSECORR_TEST_OUTPUT"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")


class TransferTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sphere = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        cls.ellipsoid = densecorr.read_mesh(os.path.join(MESHES, "ellipsoid.off"))
        cls.forward, cls.backward, _ = densecorr.map_pair(cls.sphere, cls.ellipsoid, LANDMARKS)

    def test_labels_and_fields_reach_the_ellipsoid(self):
        points = vtk_to_numpy(self.sphere.GetPoints().GetData())
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        north = numpy_to_vtk((points[:, 2] > 0).astype("int32"), deep=True, array_type=VTK_INT)
        north.SetName("North")
        height = numpy_to_vtk(points[:, 2].copy(), deep=True)
        height.SetName("Height")
        mesh.GetPointData().AddArray(north)
        mesh.GetPointData().AddArray(height)
        carried = densecorr.transfer(mesh, self.backward)
        self.assertEqual(carried.GetNumberOfPoints(), self.ellipsoid.GetNumberOfPoints())
        target = vtk_to_numpy(self.ellipsoid.GetPoints().GetData())
        labels = vtk_to_numpy(carried.GetPointData().GetArray("North"))
        values = vtk_to_numpy(carried.GetPointData().GetArray("Height"))
        # The ellipsoid is the sphere scaled by 1 along z: the true image of
        # an ellipsoid point keeps its z, and so its hemisphere.
        clear = abs(target[:, 2]) > 0.1 * abs(target[:, 2]).max()
        self.assertTrue(((labels == (target[:, 2] > 0))[clear]).all())
        self.assertTrue(set(labels.tolist()) <= {0, 1})
        # z is linear on each triangle, so the carried value is the z of the
        # point's image, to round-off.
        images = vtk_to_numpy(self.backward.GetPointData().GetArray("SourcePoint"))
        self.assertLess(abs(values - images[:, 2]).max(), 1e-12)

    def test_texture_coordinates_stay_texture_coordinates(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        points = vtk_to_numpy(mesh.GetPoints().GetData())
        uv = numpy_to_vtk((0.5 + 0.5 * points[:, :2]).copy(), deep=True)
        uv.SetName("UV")
        mesh.GetPointData().SetTCoords(uv)
        carried = densecorr.transfer(mesh, self.backward)
        self.assertIsNotNone(carried.GetPointData().GetTCoords())
        self.assertEqual(carried.GetPointData().GetTCoords().GetName(), "UV")
        self.assertEqual(carried.GetPointData().GetTCoords().GetNumberOfComponents(), 2)

    def textured_sphere(self):
        """The sphere with (u, v) = 0.5 + 0.5 (x, y) as its TCoords, and another array."""
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        points = vtk_to_numpy(mesh.GetPoints().GetData())
        uv = numpy_to_vtk((0.5 + 0.5 * points[:, :2]).copy(), deep=True)
        uv.SetName("UV")
        mesh.GetPointData().SetTCoords(uv)
        other = numpy_to_vtk(points[:, 2].copy(), deep=True)
        other.SetName("Other")
        mesh.GetPointData().AddArray(other)
        return mesh

    def test_uv_carries_only_the_texture_coordinates_blended(self):
        carried = densecorr.transfer(self.textured_sphere(), self.backward, uv=True)
        tcoords = carried.GetPointData().GetTCoords()
        self.assertIsNotNone(tcoords)
        self.assertEqual(tcoords.GetName(), "UV")
        self.assertIsNone(carried.GetPointData().GetArray("Other"))
        # (u, v) is linear on each triangle: the carried value is that of
        # the point's image, to round-off.
        images = vtk_to_numpy(self.backward.GetPointData().GetArray("SourcePoint"))
        self.assertLess(abs(vtk_to_numpy(tcoords) - (0.5 + 0.5 * images[:, :2])).max(), 1e-12)
        both = densecorr.transfer(self.textured_sphere(), self.backward, arrays=["Other"],
                                  uv=True)
        self.assertIsNotNone(both.GetPointData().GetArray("Other"))
        self.assertEqual(both.GetPointData().GetTCoords().GetName(), "UV")
        with self.assertRaises(RuntimeError) as raised:
            densecorr.transfer(densecorr.read_mesh(os.path.join(MESHES, "sphere.off")),
                               self.backward, uv=True)
        self.assertIn("no texture coordinates", str(raised.exception))

    def test_map_result_transfer_uv_from_a_textured_obj(self):
        # The sphere as an .obj whose faces give each vertex its own vt.
        mesh = self.textured_sphere()
        points = vtk_to_numpy(mesh.GetPoints().GetData())
        uv = vtk_to_numpy(mesh.GetPointData().GetTCoords())
        obj = os.path.join(OUTPUT, "python_sphere_uv.obj")
        with open(obj, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(p) for p in points)
            f.writelines("vt %r %r\n" % tuple(t) for t in uv)
            for c in range(mesh.GetNumberOfCells()):
                ids = [mesh.GetCell(c).GetPointId(k) + 1 for k in range(3)]
                f.write("f %d/%d %d/%d %d/%d\n" % tuple(i for i in ids for _ in (0, 1)))
        result = densecorr.map(obj, os.path.join(MESHES, "ellipsoid.off"), LANDMARKS)
        carried = result.transfer(uv=True)
        self.assertEqual(list(carried), ["TCoords"])
        self.assertEqual(carried["TCoords"].shape, (self.ellipsoid.GetNumberOfPoints(), 2))
        images = result.target_to_source.points
        self.assertLess(abs(carried["TCoords"] - (0.5 + 0.5 * images[:, :2])).max(), 1e-12)
        heights = result.transfer({"z": points[:, 2].copy()}, uv=True)
        self.assertEqual(sorted(heights), ["TCoords", "z"])
        with self.assertRaises(ValueError):
            result.transfer()
        with self.assertRaises(ValueError) as raised:
            result.transfer(uv=True, from_side="target")
        self.assertIn("no texture coordinates", str(raised.exception))

    def test_only_the_named_arrays_are_carried(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        for name in ("A", "B"):
            array = numpy_to_vtk(vtk_to_numpy(mesh.GetPoints().GetData())[:, 0].copy(), deep=True)
            array.SetName(name)
            mesh.GetPointData().AddArray(array)
        carried = densecorr.transfer(mesh, self.backward, arrays=["B"])
        self.assertIsNotNone(carried.GetPointData().GetArray("B"))
        self.assertIsNone(carried.GetPointData().GetArray("A"))
        with self.assertRaises(RuntimeError) as raised:
            densecorr.transfer(mesh, self.backward, arrays=["C"])
        self.assertIn("'C'", str(raised.exception))

    def test_morph_lays_the_sphere_onto_the_ellipsoid(self):
        images = vtk_to_numpy(self.forward.GetPointData().GetArray("TargetPoint"))
        own = vtk_to_numpy(self.forward.GetPoints().GetData())
        for blend in (0.0, 0.25, 1.0):
            moved = vtk_to_numpy(densecorr.morph(self.forward, blend).GetPoints().GetData())
            self.assertLess(abs(moved - ((1 - blend) * own + blend * images)).max(), 1e-12)
        with self.assertRaises(ValueError):
            densecorr.morph(self.forward, 1.5)


if __name__ == "__main__":
    unittest.main()
