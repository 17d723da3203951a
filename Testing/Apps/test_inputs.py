"""Hostile values inside well-formed files: each an error that names the
array, the index or the mesh, with a non-zero exit and nothing written."""
import math
import os
import time
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from hostile import ScratchTest, map_spheres, run, SPHERE, SPHERE_LANDMARKS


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


class InputsTest(ScratchTest):
    def test_a_mapping_with_nan_is_an_error_naming_the_array(self):
        mapping = self.path("map")
        self.assertEqual(map_spheres(mapping).returncode, 0)
        forward = os.path.join(mapping, "source_to_target.vtp")
        mesh = read(forward)
        mesh.GetPointData().GetArray("TargetPoint").SetComponent(3, 1, math.nan)
        write(mesh, forward)
        evaluation = self.path("evaluation")
        result = run("evaluate", "--mapping", mapping, "--landmarks", SPHERE_LANDMARKS,
                     "--output", evaluation)
        self.assertFailsCleanly(result, "source_to_target.vtp: point array TargetPoint has the "
                                        "non-finite value nan at index 3, component 1")
        self.assertFalse(os.path.exists(evaluation))

    def test_a_huge_part_id_is_an_error_not_gigabytes(self):
        cut = self.path("cut.vtp")
        self.assertEqual(run("cut", SPHERE, "--landmarks", SPHERE_LANDMARKS, "--side", "source",
                             "--output", cut).returncode, 0)
        mesh = read(cut)
        mesh.GetCellData().GetArray("PartId").SetComponent(5, 0, 2147483647)
        write(mesh, cut)
        flat = self.path("flat.vtp")
        started = time.monotonic()
        result = run("flatten", cut, "--output", flat)
        self.assertLess(time.monotonic() - started, 10.0)
        self.assertFailsCleanly(result, "cell 5 has the PartId 2147483647, outside 0 to")
        self.assertFalse(os.path.exists(flat))

    def test_a_zero_area_mesh_is_named(self):
        line = self.path("line.off")
        with open(line, "w") as f:
            f.write("OFF\n9 8 0\n")
            for j in range(3):
                for i in range(3):
                    f.write("%g 0 0\n" % (i + 0.5 * j))
            for j in range(2):
                for i in range(2):
                    a = 3 * j + i
                    f.write("3 %d %d %d\n3 %d %d %d\n" % (a, a + 1, a + 4, a, a + 4, a + 3))
        result = run("flatten", line, "--output", self.path("flat.vtp"))
        self.assertFailsCleanly(result, "line.off: the mesh cannot be used",
                                "every triangle has zero area")

    def test_a_directory_is_named_as_such(self):
        result = map_spheres(self.path("out"))
        self.assertEqual(result.returncode, 0)
        result = run("map", SPHERE, SPHERE, "--landmarks", self.scratch, "--output",
                     self.path("again"))
        self.assertFailsCleanly(result, "is a directory, not a landmark file")
        result = run("flatten", self.scratch, "--output", self.path("flat.vtp"))
        self.assertFailsCleanly(result, "is a directory, not a mesh file")


if __name__ == "__main__":
    unittest.main()
