# SPDX-License-Identifier: GPL-3.0-or-later
"""`densecorr transfer` and `densecorr morph` on a suite case with ground
truth: a label field carried through the map lands on the right vertices,
a scalar field stays close to the truth, and the morph lays one mesh onto
the other."""
import csv
import os
import shutil
import subprocess
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

APP = os.environ["DENSECORR_APP"]
OUTPUT = os.path.join(os.environ["DENSECORR_TEST_OUTPUT"], "transfer")
CASE = "limb_thick"


def run(*args):
    return subprocess.run([APP, *args], capture_output=True, text=True)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write(mesh, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.SetDataModeToBinary()
    writer.Write()


def band(x):
    """Four bands along the limb's axis: a segmentation with straight cuts."""
    return min(3, max(0, int((x + 2.0) // 1.0)))


class TransferTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUTPUT, ignore_errors=True)
        os.makedirs(OUTPUT)
        suite = os.path.join(OUTPUT, "suite")
        assert run("suite", "--output", suite).returncode == 0
        cls.case = os.path.join(suite, CASE)
        cls.map = os.path.join(OUTPUT, "map")
        result = run("map", os.path.join(cls.case, "source.vtp"),
                     os.path.join(cls.case, "target.vtp"), "--landmarks",
                     os.path.join(cls.case, "landmarks.json"), "--output", cls.map)
        assert result.returncode == 0, result.stderr
        # The target with labels (its bands) and a scalar (its height z).
        cls.target = read(os.path.join(cls.case, "target.vtp"))
        labels, height = vtkIntArray(), vtkDoubleArray()
        labels.SetName("Band")
        height.SetName("Height")
        for i in range(cls.target.GetNumberOfPoints()):
            p = cls.target.GetPoint(i)
            labels.InsertNextValue(band(p[0]))
            height.InsertNextValue(p[2])
        cls.target.GetPointData().AddArray(labels)
        cls.target.GetPointData().AddArray(height)
        cls.labelled = os.path.join(OUTPUT, "target_labelled.vtp")
        write(cls.target, cls.labelled)

    def truth(self):
        """Each source vertex's true image on the target: a triangle and weights."""
        with open(os.path.join(self.case, "ground_truth.csv"), newline="") as f:
            return [(int(r["target_cell"]), [float(r["b0"]), float(r["b1"]), float(r["b2"])])
                    for r in csv.DictReader(f)]

    def test_labels_land_on_the_true_vertices(self):
        carried = os.path.join(OUTPUT, "source_labelled.vtp")
        result = run("transfer", self.map, "--from", "target", "--mesh", self.labelled,
                     "--output", carried)
        self.assertEqual(result.returncode, 0, result.stderr)
        source = read(carried)
        labels = source.GetPointData().GetArray("Band")
        self.assertEqual(labels.GetDataType(), vtkIntArray().GetDataType())
        target_labels = self.target.GetPointData().GetArray("Band")
        right = 0
        truth = self.truth()
        for v, (cell, weights) in enumerate(truth):
            corners = [self.target.GetCell(cell).GetPointId(k) for k in range(3)]
            expected = target_labels.GetValue(corners[weights.index(max(weights))])
            right += labels.GetValue(v) == expected
            # Never a blend: every carried label is one the target has.
            self.assertIn(labels.GetValue(v), (0, 1, 2, 3))
        fraction = right / len(truth)
        print("labels right: %.4f of %d vertices" % (fraction, len(truth)))
        self.assertGreater(fraction, 0.97)

    def test_a_scalar_is_interpolated_close_to_the_truth(self):
        carried = os.path.join(OUTPUT, "source_height.vtp")
        result = run("transfer", self.map, "--from", "target", "--mesh", self.labelled,
                     "--arrays", "Height", "--output", carried)
        self.assertEqual(result.returncode, 0, result.stderr)
        source = read(carried)
        self.assertIsNone(source.GetPointData().GetArray("Band"))
        height = source.GetPointData().GetArray("Height")
        errors = []
        for v, (cell, weights) in enumerate(self.truth()):
            corners = [self.target.GetCell(cell).GetPointId(k) for k in range(3)]
            expected = sum(w * self.target.GetPoint(c)[2] for w, c in zip(weights, corners))
            errors.append(abs(height.GetValue(v) - expected))
        mean = sum(errors) / len(errors)
        print("height error: mean %.5f, max %.5f" % (mean, max(errors)))
        # The limb is 0.5 to 0.8 thick: the map's own error, about 0.012 of
        # sqrt(area) (~6.5), is what the values can be off by.
        self.assertLess(mean, 0.03)

    def test_morph_lays_the_source_onto_the_target(self):
        for blend in ("0", "0.5", "1"):
            morphed = os.path.join(OUTPUT, "morph_%s.vtp" % blend)
            result = run("morph", self.map, "--from", "source", "--blend", blend,
                         "--output", morphed)
            self.assertEqual(result.returncode, 0, result.stderr)
        mapped = read(os.path.join(self.map, "source_to_target.vtp"))
        images = mapped.GetPointData().GetArray("TargetPoint")
        start, half, end = (read(os.path.join(OUTPUT, "morph_%s.vtp" % b))
                            for b in ("0", "0.5", "1"))
        self.assertEqual(end.GetNumberOfCells(), mapped.GetNumberOfCells())
        for i in range(0, mapped.GetNumberOfPoints(), 7):
            for k in range(3):
                self.assertAlmostEqual(start.GetPoint(i)[k], mapped.GetPoint(i)[k], places=12)
                self.assertAlmostEqual(end.GetPoint(i)[k], images.GetComponent(i, k), places=12)
                self.assertAlmostEqual(half.GetPoint(i)[k],
                                       0.5 * (mapped.GetPoint(i)[k] + images.GetComponent(i, k)),
                                       places=12)

    def test_bad_input_names_what_is_wrong_and_writes_nothing(self):
        out = os.path.join(OUTPUT, "never.vtp")
        for args, message in [
                (("transfer", self.map, "--from", "target", "--mesh", self.labelled,
                  "--arrays", "Nope", "--output", out), "'Nope'"),
                (("transfer", OUTPUT, "--from", "target", "--mesh", self.labelled,
                  "--output", out), "has no target_to_source.vtp"),
                # The source's map against the target's triangles: not its mesh.
                (("transfer", self.map, "--from", "source", "--mesh", self.labelled,
                  "--output", out), "is not the source mesh of the map"),
                (("morph", self.map, "--from", "source", "--blend", "2", "--output", out),
                 "--blend")]:
            with self.subTest(args=args):
                result = run(*args)
                self.assertNotEqual(result.returncode, 0)
                self.assertIn(message, result.stderr)
                self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
