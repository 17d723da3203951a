"""The stage parameters on the command line (issue 12): `densecorr map`
takes every one of vtkDCDenseCorrespondence's, `cut` and `flatten` their
stage's, in one spelling; bad values are usage errors (exit 2) that name the
option and what it accepts, before any work."""
import json
import os

from hostile import ScratchTest, map_spheres, run, SPHERE, SPHERE_LANDMARKS

# (option, bad value, what the message must say), for every valued option.
BAD_VALUES = [
    ("--geodesic-method", "dijkstra",
     "--geodesic-method must be one of smooth, edge-dijkstra, not 'dijkstra'"),
    ("--snap", "0.5", "--snap must be a number from 0 to 0.3, not '0.5'"),
    ("--snap", "a lot", "--snap must be a number from 0 to 0.3, not 'a lot'"),
    ("--maximum-iterations", "1.5",
     "--maximum-iterations must be an integer from 0 to 1000, not '1.5'"),
    ("--maximum-iterations", "-1",
     "--maximum-iterations must be an integer from 0 to 1000, not '-1'"),
    ("--minimum-angle", "61", "--minimum-angle must be a number from 0 to 60, not '61'"),
    ("--maximum-angle", "nan", "--maximum-angle must be a number from 60 to 180, not 'nan'"),
    ("--reference", "lower",
     "--reference must be one of lower-distortion, source, target, not 'lower'"),
    ("--maximum-steps", "0", "--maximum-steps must be an integer from 1 to 1000000, not '0'"),
    ("--outside-tolerance", "-0.1",
     "--outside-tolerance must be off or a number of at least 0, not '-0.1'"),
    ("--outside-tolerance", "inf",
     "--outside-tolerance must be off or a number of at least 0, not 'inf'"),
]
RENAMED = [("--geodesic", "smooth", "--geodesic-method"),
           ("--max-iterations", "5", "--maximum-iterations"),
           ("--allow-non-disk", None, "--allow-non-disk-parts"),
           ("--keep-holes", None, "--no-fill-holes")]


class StageOptionsTest(ScratchTest):
    def test_bad_values_are_usage_errors_naming_the_option(self):
        for option, value, message in BAD_VALUES:
            with self.subTest(option=option, value=value):
                output = self.path("map")
                result = map_spheres(output, option, value)
                self.assertFailsCleanly(result, "densecorr map: " + message, code=2)
                self.assertIn("usage: densecorr map", result.stderr)
                self.assertFalse(os.path.exists(output))

    def test_cut_and_flatten_check_theirs_alike(self):
        cut = ["cut", SPHERE, "--landmarks", SPHERE_LANDMARKS, "--side", "source", "--output",
               self.path("cut.vtp")]
        for option, value, message in BAD_VALUES[:2]:
            self.assertFailsCleanly(run(*cut, option, value), "densecorr cut: " + message, code=2)
        flatten = ["flatten", SPHERE, "--output", self.path("flat.vtp")]
        for option, value, message in BAD_VALUES[3:7]:
            self.assertFailsCleanly(run(*flatten, option, value), "densecorr flatten: " + message,
                                    code=2)
        # Each command takes its own stage's options only.
        self.assertFailsCleanly(run(*flatten, "--reference", "source"),
                                "unknown option --reference", code=2)
        self.assertEqual(os.listdir(self.scratch), [])

    def test_fill_holes_and_no_fill_holes_contradict(self):
        result = map_spheres(self.path("map"), "--fill-holes", "--no-fill-holes")
        self.assertFailsCleanly(result, "--fill-holes and --no-fill-holes contradict each other",
                                code=2)

    def test_the_old_spellings_say_the_new_one(self):
        for old, value, new in RENAMED:
            with self.subTest(option=old):
                extra = [old] if value is None else [old, value]
                result = run("cut", SPHERE, "--landmarks", SPHERE_LANDMARKS, "--side", "source",
                             "--output", self.path("cut.vtp"), *extra)
                if old == "--max-iterations":
                    result = run("flatten", SPHERE, "--output", self.path("f.vtp"), *extra)
                self.assertFailsCleanly(
                    result, "unknown option %s: it is spelled %s now" % (old, new), code=2)

    def test_help_lists_every_option(self):
        usage = run("map", "--help").stdout
        for option in ("--geodesic-method smooth|edge-dijkstra", "--allow-non-disk-parts",
                       "--fill-holes, --no-fill-holes", "--snap X", "--maximum-iterations N",
                       "--minimum-angle DEG", "--maximum-angle DEG",
                       "--reference lower-distortion|source|target", "--maximum-steps N",
                       "--refine, --no-refine", "--refinement-maximum-iterations N",
                       "--refinement-relative-decrease X", "--outside-tolerance X|off"):
            self.assertIn(option, usage)
        self.assertIn("--snap X", run("cut", "--help").stdout)
        self.assertIn("--maximum-angle DEG", run("flatten", "--help").stdout)

    def test_every_map_option_reaches_its_stage(self):
        output = self.path("map")
        result = map_spheres(output, "--geodesic-method", "edge-dijkstra",
                             "--allow-non-disk-parts", "--no-fill-holes", "--snap", "0.05",
                             "--no-automatic-slits",
                             "--maximum-iterations", "0", "--minimum-angle", "5",
                             "--maximum-angle", "170", "--reference", "source",
                             "--maximum-steps", "777", "--refine",
                             "--refinement-maximum-iterations", "7",
                             "--refinement-relative-decrease", "0.25",
                             "--outside-tolerance", "0.5")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(output, "report.json")) as f:
            report = json.load(f)
        self.assertEqual(report["parameters"], {
            "geodesic_method": "edge-dijkstra", "allow_non_disk_parts": True,
            "automatic_slits": False, "fill_holes": False, "snap": 0.05, "maximum_iterations": 0, "minimum_angle": 5.0,
            "maximum_angle": 170.0, "reference": "source", "maximum_steps": 777,
            "refine": True, "refinement_maximum_iterations": 7,
            "refinement_relative_decrease": 0.25, "outside_tolerance": 0.5})
        # What the stages did with them: no ABF++ iteration (so no part
        # converged), every boundary from the source.
        for part in report["parts"]:
            for side in ("source_flattening", "target_flattening"):
                self.assertEqual(part[side]["iterations"], 0)
                self.assertFalse(part[side]["converged"])
            self.assertEqual(part["boundary_from"], "source")
            self.assertLessEqual(part["refinement"]["iterations"], 7)
            self.assertLessEqual(part["refinement"]["after"]["energy"],
                                 part["refinement"]["before"]["energy"])
        self.assertLessEqual(report["map_refinement"]["after"]["energy"],
                             report["map_refinement"]["before"]["energy"])

    def test_map_defaults_in_the_report(self):
        output = self.path("map")
        result = map_spheres(output)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(output, "report.json")) as f:
            report = json.load(f)
        self.assertEqual(report["parameters"], {
            "geodesic_method": "smooth", "allow_non_disk_parts": False,
            "automatic_slits": True, "fill_holes": True,
            "snap": 0.001, "maximum_iterations": 20, "minimum_angle": 1.0,
            "maximum_angle": 179.0, "reference": "lower-distortion", "maximum_steps": 2000,
            "refine": False, "refinement_maximum_iterations": 20,
            "refinement_relative_decrease": 0.01, "outside_tolerance": "off"})
        for part in report["parts"]:
            self.assertEqual(part["source_flattening"]["method"], "ABF++")
            self.assertTrue(part["source_flattening"]["converged"])
            self.assertGreater(part["source_flattening"]["iterations"], 0)

    def test_flatten_takes_its_options(self):
        output = self.path("flat.vtp")
        cut = self.path("cut.vtp")
        result = run("cut", SPHERE, "--landmarks", SPHERE_LANDMARKS, "--side", "source",
                     "--output", cut, "--geodesic-method", "edge-dijkstra", "--snap", "0.1")
        self.assertEqual(result.returncode, 0, result.stderr)
        result = run("flatten", cut, "--output", output, "--maximum-iterations", "0",
                     "--minimum-angle", "2", "--maximum-angle", "175")
        self.assertEqual(result.returncode, 0, result.stderr)
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

        reader = vtkXMLPolyDataReader()
        reader.SetFileName(output)
        reader.Update()
        field = reader.GetOutput().GetFieldData()
        for name in ("PartIterations", "PartConverged"):
            self.assertEqual(field.GetArray(name).GetRange(), (0.0, 0.0), name)


if __name__ == "__main__":
    unittest.main()
