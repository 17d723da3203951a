"""densecorr.map: the whole job from Python with file names, vtkPolyData or
numpy inputs; numpy maps, the report, transfer and morph on the result."""
import os
import unittest

import densecorr
import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
SPHERE = os.path.join(MESHES, "sphere.off")
ELLIPSOID = os.path.join(MESHES, "ellipsoid.off")


def as_numpy(poly):
    points = vtk_to_numpy(poly.GetPoints().GetData()).copy()
    triangles = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3).copy()
    return points, triangles


class ApiTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.result = densecorr.map(SPHERE, ELLIPSOID, LANDMARKS)

    def test_maps_as_numpy(self):
        forward = self.result.source_to_target
        self.assertEqual(forward.cell_ids.shape, (162,))
        self.assertEqual(forward.barycentric.shape, (162, 3))
        self.assertEqual(forward.points.shape, (162, 3))
        self.assertTrue((forward.cell_ids >= 0).all())
        self.assertLess(abs(forward.barycentric.sum(axis=1) - 1).max(), 1e-9)
        self.assertEqual(self.result.target_to_source.points.shape[1], 3)

    def test_numpy_and_polydata_inputs_map_as_files_do(self):
        sphere, ellipsoid = densecorr.read_mesh(SPHERE), densecorr.read_mesh(ELLIPSOID)
        for source, target in ((as_numpy(sphere), as_numpy(ellipsoid)), (sphere, ellipsoid)):
            other = densecorr.map(source, target, LANDMARKS)
            self.assertTrue(numpy.array_equal(other.source_to_target.points,
                                              self.result.source_to_target.points))
            self.assertTrue(numpy.array_equal(other.target_to_source.cell_ids,
                                              self.result.target_to_source.cell_ids))

    def test_report_and_options(self):
        result = densecorr.map(SPHERE, ELLIPSOID, LANDMARKS, maximum_steps=500)
        names = [stage["stage"] for stage in result.report["stages"]]
        self.assertEqual(len(names), result.job.NUMBER_OF_STAGES)
        self.assertIn("cut source", names)
        self.assertGreater(sum(stage["seconds"] for stage in result.report["stages"]), 0)
        self.assertEqual(result.report["parameters"]["maximum_steps"], 500)
        self.assertEqual(result.report["parameters"]["reference"], "lower-distortion")
        self.assertEqual(result.job.GetMaximumSteps(), 500)
        self.assertIsInstance(result.report["warnings"], list)
        self.assertEqual(result.report["source"]["file"], SPHERE)
        self.assertEqual(result.report["landmarks"], LANDMARKS)
        self.assertEqual(result.report["source"]["points"], 162)
        # The parts as report.json gives them: two, each with its figures.
        parts = result.report["parts"]
        self.assertEqual(len(parts), 2)
        self.assertEqual(parts[0]["cage"]["flipped"], 0)
        self.assertIn(parts[0]["source_flattening"]["method"], ("ABF++", "LSCM", "common disk"))
        self.assertEqual(result.report["flipped_triangles"], {"source": 0, "target": 0})

    def test_report_is_what_the_command_line_writes(self):
        import json
        import subprocess
        import tempfile

        with tempfile.TemporaryDirectory() as scratch:
            output = os.path.join(scratch, "map")
            subprocess.run([os.environ["DENSECORR_APP"], "map", SPHERE, ELLIPSOID, "--landmarks",
                            LANDMARKS, "--output", output], check=True, capture_output=True)
            with open(os.path.join(output, "report.json")) as f:
                written = json.load(f)
        report = dict(self.result.report)
        self.assertEqual(set(report) - {"warnings"}, set(written) - {"total_seconds"})
        for key in ("parameters", "flipped_triangles", "source", "target"):
            self.assertEqual(report[key], written[key], key)
        for part, written_part in zip(report["parts"], written["parts"]):
            self.assertEqual(part["cage"]["steps"], written_part["cage"]["steps"])
            self.assertEqual(part["landmarks"], written_part["landmarks"])

    def test_transfer_and_morph(self):
        points = vtk_to_numpy(densecorr.read_mesh(SPHERE).GetPoints().GetData())
        carried = self.result.transfer({"north": (points[:, 2] > 0).astype(numpy.int32),
                                        "height": points[:, 2].copy()})
        self.assertEqual(carried["north"].dtype, numpy.int32)
        self.assertEqual(len(carried["height"]), len(self.result.target_to_source.points))
        self.assertLess(abs(carried["height"] - self.result.target_to_source.points[:, 2]).max(),
                        1e-12)
        morphed = vtk_to_numpy(self.result.morph(1.0).GetPoints().GetData())
        self.assertLess(abs(morphed - self.result.source_to_target.points).max(), 1e-12)

    def test_bad_inputs_say_what_is_wrong(self):
        points, triangles = as_numpy(densecorr.read_mesh(SPHERE))
        for source, message in [((points[:, :2], triangles), "V by 3"),
                                ((points, triangles + 1000), "outside"),
                                (42, "file name, vtkPolyData")]:
            with self.subTest(message=message):
                with self.assertRaises((ValueError, TypeError)) as raised:
                    densecorr.map(source, ELLIPSOID, LANDMARKS)
                self.assertIn(message, str(raised.exception))
        with self.assertRaises(ValueError):
            self.result.transfer({"short": numpy.zeros(3)})
        with self.assertRaises(ValueError):
            self.result.morph(from_side="sideways")


if __name__ == "__main__":
    unittest.main()
