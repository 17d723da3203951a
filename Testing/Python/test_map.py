"""densecorr map from the command line: FORMATS.md outputs, report, errors."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

APP = os.environ["DENSECORR_APP"]
MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")


def run_map(output, landmarks=LANDMARKS):
    return subprocess.run([APP, "map", os.path.join(MESHES, "sphere.off"),
                           os.path.join(MESHES, "ellipsoid.off"), "--landmarks", landmarks,
                           "--output", output], capture_output=True, text=True)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


class MapTest(unittest.TestCase):
    def setUp(self):
        self.scratch = tempfile.mkdtemp(dir=os.environ["DENSECORR_TEST_OUTPUT"])

    def tearDown(self):
        shutil.rmtree(self.scratch)

    def test_outputs_follow_formats(self):
        output = os.path.join(self.scratch, "map")
        result = run_map(output)
        self.assertEqual(result.returncode, 0, result.stderr)
        forward = read(os.path.join(output, "source_to_target.vtp"))
        backward = read(os.path.join(output, "target_to_source.vtp"))
        self.assertEqual(forward.GetNumberOfPoints(), 162)
        self.assertEqual(backward.GetNumberOfPoints(), 162)
        for mesh, prefix in ((forward, "Target"), (backward, "Source")):
            cells = mesh.GetPointData().GetArray(prefix + "CellId")
            self.assertEqual(cells.GetClassName(), "vtkIdTypeArray")
            self.assertEqual(mesh.GetPointData().GetArray(prefix + "Barycentric").GetNumberOfComponents(), 3)
            self.assertTrue(mesh.GetPointData().GetArray(prefix + "Point").IsA("vtkDoubleArray"))
            self.assertGreaterEqual(cells.GetRange()[0], 0)
            self.assertLess(cells.GetRange()[1], 320)
        # The ellipsoid is the sphere scaled by (0.4, 0.6, 1) with the same
        # connectivity: the map should land near the scaled point.
        # With 7 landmarks the map is not that affine map, but close to it:
        # distances relative to the ellipsoid's size (its long axis is 1).
        images = forward.GetPointData().GetArray("TargetPoint")
        errors = []
        for i in range(forward.GetNumberOfPoints()):
            x = forward.GetPoint(i)
            expected = (0.4 * x[0], 0.6 * x[1], x[2])
            errors.append(sum((a - b) ** 2 for a, b in zip(images.GetTuple3(i), expected)) ** 0.5)
        print("distance to the affine map: mean %.4f, max %.4f" % (sum(errors) / len(errors), max(errors)))
        self.assertLess(sum(errors) / len(errors), 0.12)
        self.assertLess(max(errors), 0.2)
        with open(os.path.join(output, "report.json")) as f:
            report = json.load(f)
        self.assertEqual(report["format"], "densecorr-report")
        self.assertEqual(len(report["stages"]), 8)
        self.assertIsNone(report["map_refinement"])
        self.assertEqual(len(report["parts"]), 2)
        self.assertEqual(report["flipped_triangles"], {"source": 0, "target": 0})
        for part in report["parts"]:
            self.assertIn(part["boundary_from"], ("source", "target"))
            self.assertLess(part["cage"]["landmark_residual_after"], 1e-9)

    def test_failure_leaves_the_output_untouched(self):
        output = os.path.join(self.scratch, "kept")
        self.assertEqual(run_map(output).returncode, 0)
        earlier = {name: open(os.path.join(output, name), "rb").read()
                   for name in os.listdir(output)}
        bad = os.path.join(self.scratch, "bad.landmarks.json")
        with open(bad, "w") as f:
            f.write('{"format": "densecorr-landmarks", "version": 1, "landmarks": ['
                    '{"name": "tip", "source": {"vertex": 5000}, "target": {"vertex": 0}}]}')
        result = run_map(output, bad)
        self.assertEqual(result.returncode, 1)
        self.assertIn("tip", result.stderr)
        self.assertEqual({name: open(os.path.join(output, name), "rb").read()
                          for name in os.listdir(output)}, earlier)
        self.assertEqual([name for name in os.listdir(self.scratch) if name.startswith(".")], [])

    def test_usage_errors_exit_2(self):
        result = subprocess.run([APP, "map", "only-one.off"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("usage: densecorr map", result.stderr)


if __name__ == "__main__":
    unittest.main()
