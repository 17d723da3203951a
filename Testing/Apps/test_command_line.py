"""densecorr's command line: repeated or missing option values, --help,
and outputs that would overwrite inputs are errors before any work."""
import os
import shutil
import unittest

from hostile import ScratchTest, map_spheres, run, SPHERE, SPHERE_LANDMARKS

COMMANDS = ["map", "cut", "flatten", "evaluate", "suite", "benchmark"]


class CommandLineTest(ScratchTest):
    def test_every_command_prints_its_usage_on_help(self):
        for command in COMMANDS:
            for flag in ("--help", "-h"):
                result = run(command, flag)
                self.assertEqual(result.returncode, 0, command + result.stderr)
                self.assertTrue(result.stdout.startswith("usage: densecorr " + command),
                                result.stdout)

    def test_a_repeated_option_is_an_error(self):
        result = map_spheres(self.path("a"), "--output", self.path("b"))
        self.assertFailsCleanly(result, "option --output is given twice", code=2)
        self.assertEqual(os.listdir(self.scratch), [])

    def test_an_option_is_not_taken_as_a_value(self):
        result = map_spheres("--pictures")
        self.assertFailsCleanly(result, "option --output needs a value, not the option --pictures",
                                code=2)
        self.assertFalse(os.path.exists("--pictures"))

    def test_an_output_that_would_overwrite_an_input_is_refused(self):
        paths = self.path("paths.vtp")
        landmarks = self.path("l.json")
        shutil.copy(SPHERE_LANDMARKS, landmarks)
        with open(paths, "w") as f:
            f.write("mine")
        result = run("cut", SPHERE, "--landmarks", landmarks, "--side", "source",
                     "--paths", paths, "--output", paths)
        self.assertFailsCleanly(result, "--paths and --output name the same file", code=2)
        result = run("cut", SPHERE, "--landmarks", landmarks, "--side", "source",
                     "--output", landmarks)
        self.assertFailsCleanly(result, "is also --landmarks", code=2)
        with open(paths) as f:
            self.assertEqual(f.read(), "mine")
        with open(landmarks) as f, open(SPHERE_LANDMARKS) as g:
            self.assertEqual(f.read(), g.read())


if __name__ == "__main__":
    unittest.main()
