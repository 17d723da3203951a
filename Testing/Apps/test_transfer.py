# SPDX-License-Identifier: GPL-3.0-or-later
"""`densecorr transfer` and `densecorr morph` on a suite case with ground
truth: a label field carried through the map lands on the right vertices,
a scalar field stays close to the truth, and the morph lays one mesh onto
the other."""
import csv
import math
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


def write_obj(mesh, uv, path, seam=False):
    """`mesh` as an .obj whose faces give each vertex its own vt (f v/v),
    full precision; with `seam`, the first face names a second vt for its
    first corner, a texture seam."""
    lines = ["v %r %r %r" % mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]
    lines += ["vt %r %r" % uv.GetTuple2(i) for i in range(mesh.GetNumberOfPoints())]
    lines.append("vt 0.123 0.456")
    for c in range(mesh.GetNumberOfCells()):
        ids = [mesh.GetCell(c).GetPointId(k) + 1 for k in range(3)]
        texture = [mesh.GetNumberOfPoints() + 1 if seam and c == 0 and k == 0 else ids[k]
                   for k in range(3)]
        lines.append("f " + " ".join("%d/%d" % corner for corner in zip(ids, texture)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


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
        # The source textured: (u, v) a linear function of the position, u
        # along the limb's axis, v across it, each 0 to 1 over the bounds.
        cls.source = read(os.path.join(cls.case, "source.vtp"))
        b = cls.source.GetBounds()
        cls.uv_gradient = (1.0 / (b[1] - b[0]), 1.0 / (b[3] - b[2] + b[5] - b[4]))
        uv, other = vtkDoubleArray(), vtkDoubleArray()
        uv.SetName("UV")
        uv.SetNumberOfComponents(2)
        other.SetName("Other")
        for i in range(cls.source.GetNumberOfPoints()):
            p = cls.source.GetPoint(i)
            uv.InsertNextTuple2((p[0] - b[0]) * cls.uv_gradient[0],
                                (p[1] - b[2] + p[2] - b[4]) * cls.uv_gradient[1])
            other.InsertNextValue(1.0)
        cls.source.GetPointData().SetTCoords(uv)
        cls.source.GetPointData().AddArray(other)
        cls.textured = os.path.join(OUTPUT, "source_textured.vtp")
        write(cls.source, cls.textured)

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

    def carried_uv(self, mesh, name):
        carried = os.path.join(OUTPUT, name)
        result = run("transfer", self.map, "--from", "source", "--mesh", mesh, "--uv",
                     "--output", carried)
        self.assertEqual(result.returncode, 0, result.stderr)
        return read(carried)

    def test_uv_carries_the_texture_to_where_the_truth_says(self):
        target = self.carried_uv(self.textured, "target_textured.vtp")
        uv = target.GetPointData().GetTCoords()
        self.assertIsNotNone(uv)
        self.assertEqual(uv.GetName(), "UV")
        self.assertEqual(uv.GetNumberOfComponents(), 2)
        # Only the texture coordinates: "Other" stays behind.
        self.assertIsNone(target.GetPointData().GetArray("Other"))
        # Each target point's (u, v) is the blend of the source's at its image.
        source_uv = self.source.GetPointData().GetTCoords()
        cells = target.GetPointData().GetArray("SourceCellId")
        weights = target.GetPointData().GetArray("SourceBarycentric")
        worst = 0.0
        for t in range(target.GetNumberOfPoints()):
            corners = [self.source.GetCell(int(cells.GetValue(t))).GetPointId(k)
                       for k in range(3)]
            w = weights.GetTuple3(t)
            for c in range(2):
                blend = sum(w[k] * source_uv.GetComponent(corners[k], c) for k in range(3))
                worst = max(worst, abs(uv.GetComponent(t, c) - blend))
        self.assertLess(worst, 1e-12)
        # Against the truth: the carried (u, v) at each source vertex's true
        # image on the target is the vertex's own, up to the map's error.
        # (u, v) is linear in the position, so there it is exactly the
        # (u, v) of the source point the map sends that image back to
        # (the blend of SourcePoint): its error is the gradient times that
        # point's distance from the vertex, never more than
        # |gradient| = sqrt(g_u^2 + 2 g_v^2) times it.
        images = target.GetPointData().GetArray("SourcePoint")
        bound = (self.uv_gradient[0] ** 2 + 2 * self.uv_gradient[1] ** 2) ** 0.5
        errors, distances = [], []
        for v, (cell, w) in enumerate(self.truth()):
            corners = [target.GetCell(cell).GetPointId(k) for k in range(3)]
            at_truth = [sum(w[k] * uv.GetComponent(corners[k], c) for k in range(3))
                        for c in range(2)]
            back = [sum(w[k] * images.GetComponent(corners[k], c) for k in range(3))
                    for c in range(3)]
            own = source_uv.GetTuple2(v)
            errors.append(math.dist(at_truth, own))
            distances.append(math.dist(back, self.source.GetPoint(v)))
            self.assertLessEqual(errors[-1], bound * distances[-1] + 1e-9)
        errors.sort()
        mean, p90 = sum(errors) / len(errors), errors[int(0.9 * len(errors))]
        print("uv error at the true images: mean %.5f, p90 %.5f, max %.5f; the map's distance "
              "error there: mean %.5f; uv gradient %.4f, %.4f"
              % (mean, p90, errors[-1], sum(distances) / len(distances), *self.uv_gradient))
        # Measured at the small size: mean 0.0094, p90 0.018, max 0.024, the
        # map's distance error 0.025 (0.0118 of sqrt(area), the suite's
        # ground-truth figure for this case), the gradient 0.345 along the
        # axis, where most of the error lies, and 1.0 across it. The
        # thresholds are about twice the measured figures, and a third of
        # the worst a map just at the suite's target (0.02 of sqrt(area),
        # 0.042 here) could give through |gradient| (1.44): 0.06.
        self.assertLess(mean, 0.02)
        self.assertLess(p90, 0.04)

    def test_uv_from_an_obj_with_one_vt_per_vertex(self):
        """The same texture from an .obj (its vt as point TCoords) as from the .vtp."""
        obj = os.path.join(OUTPUT, "source_textured.obj")
        write_obj(self.source, self.source.GetPointData().GetTCoords(), obj)
        from_obj = self.carried_uv(obj, "target_textured_obj.vtp")
        from_vtp = self.carried_uv(self.textured, "target_textured_vtp.vtp")
        uv = from_obj.GetPointData().GetTCoords()
        self.assertIsNotNone(uv)
        self.assertEqual(uv.GetName(), "TCoords")
        expected = from_vtp.GetPointData().GetTCoords()
        worst = max(abs(uv.GetComponent(t, c) - expected.GetComponent(t, c))
                    for t in range(uv.GetNumberOfTuples()) for c in range(2))
        self.assertLess(worst, 1e-12)

    def test_uv_without_texture_coordinates_names_the_mesh_and_why(self):
        out = os.path.join(OUTPUT, "never_uv.vtp")
        seam = os.path.join(OUTPUT, "source_seam.obj")
        write_obj(self.source, self.source.GetPointData().GetTCoords(), seam, seam=True)
        for mesh, side, message in [
                (self.labelled, "target", "has no texture coordinates (point TCoords) for --uv"),
                (seam, "source", "vertex %d has two texture coordinates"
                 % self.source.GetCell(0).GetPointId(0)),
                (seam, "source", "a texture seam")]:
            with self.subTest(mesh=mesh, message=message):
                result = run("transfer", self.map, "--from", side, "--mesh", mesh, "--uv",
                             "--output", out)
                self.assertNotEqual(result.returncode, 0)
                self.assertIn(mesh, result.stderr)
                self.assertIn(message, result.stderr)
                self.assertFalse(os.path.exists(out))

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
