"""densecorr.batch: the batch from Python maps as `densecorr batch` does, in
this process and on two pvbatch MPI ranks (pvbatch --mpi --symmetric), and
says what is wrong when it cannot run."""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Apps"))

import densecorr  # noqa: E402
from batch_targets import BatchTargets, mapped_images  # noqa: E402
from hostile import SPHERE, run  # noqa: E402

MAPPED = ["t0", "t1", "t2", "t4"]


class BatchAPITest(BatchTargets):
    def command_batch(self, output, *options):
        run("batch", SPHERE, "--landmarks", self.template_landmarks, "--targets", self.manifest,
            "--output", self.path(output), *options)

    def assertMapsAsTheCommand(self, output):
        for name in MAPPED:
            ours = mapped_images(self.path(output, name, "source_to_target.vtp"))
            command = mapped_images(self.path("command", name, "source_to_target.vtp"))
            self.assertLessEqual(max(math.dist(a, b) for a, b in zip(ours, command)), 1e-9, name)

    def test_maps_as_the_command_and_returns_the_summary(self):
        self.command_batch("command", "--no-automatic-slits", "--maximum-steps", "3000")
        summary = densecorr.batch(SPHERE, self.template_landmarks, self.manifest,
                                  self.path("python"), automatic_slits=False, maximum_steps=3000,
                                  refine=False)
        with open(self.path("python", "t0", "report.json")) as f:
            parameters = json.load(f)["parameters"]
        self.assertEqual((parameters["automatic_slits"], parameters["maximum_steps"]),
                         (False, 3000))
        self.assertEqual((summary["mapped"], summary["failed"]), (4, 1))
        statuses = {row["id"]: row["status"] for row in summary["targets"]}
        self.assertEqual(statuses, {"t0": "mapped", "t1": "mapped", "t2": "mapped",
                                    "t3": "failed", "t4": "mapped"})
        self.assertIn('has no landmark "south"',
                      next(row["error"] for row in summary["targets"] if row["id"] == "t3"))
        self.assertMapsAsTheCommand("python")

    def on_two_ranks(self, launcher, script, rank_expression):
        """Runs `script` (Python, with the batch's arguments as `arguments`)
        on two MPI ranks of `launcher`; each rank writes the JSON value of
        the script's `result`, read back here in rank order."""
        mpirun = shutil.which("mpirun")
        program = shutil.which(launcher[0])
        if not mpirun or not program:
            self.skipTest("no mpirun or no %s" % launcher[0])
        path = self.path("script.py")
        with open(path, "w") as f:
            f.write("import json, os, densecorr\n"
                    "arguments = (%r, %r, %r, %r)\n%s\n"
                    "with open(%r %% (%s), 'w') as f:\n"
                    "    json.dump(result, f)\n"
                    % (SPHERE, self.template_landmarks, self.manifest, self.path("ranks"), script,
                       self.path("result_%d.json"), rank_expression))
        completed = subprocess.run(
            [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", program,
             *launcher[1:], path], capture_output=True, text=True, timeout=180)
        if "built without MPI" in completed.stderr:
            self.skipTest("densecorr was built without MPI")
        self.assertEqual(completed.returncode, 0, completed.stdout + completed.stderr)
        self.assertIn("[rank 1]", completed.stdout)
        results = []
        for rank in (0, 1):
            with open(self.path("result_%d.json" % rank)) as f:
                results.append(json.load(f))
        return results

    def test_two_pvbatch_ranks_map_as_the_command_does(self):
        self.command_batch("command")
        results = self.on_two_ranks(
            ["pvbatch", "--mpi", "--symmetric", "--force-offscreen-rendering"],
            "summary = densecorr.batch(*arguments)\n"
            "result = [summary['mapped'], summary['failed']]\n"
            "from paraview import servermanager",
            "servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()")
        # Every rank returns the summary that rank 0 wrote.
        self.assertEqual(results, [[4, 1], [4, 1]])
        self.assertMapsAsTheCommand("ranks")

    def test_two_python_ranks_run_two_batches(self):
        # MPI is joined once per process: a second batch in the same ranks
        # (here, the resume of the first) must find it still there.
        results = self.on_two_ranks(
            [sys.executable],
            "first = densecorr.batch(*arguments)\n"
            "second = densecorr.batch(*arguments)\n"
            "result = [first['mapped'], second['done_earlier']]",
            "int(os.environ['OMPI_COMM_WORLD_RANK'])")
        self.assertEqual(results, [[4, 4], [4, 4]])

    def test_what_cannot_run_raises_with_the_reason(self):
        with self.assertRaisesRegex(RuntimeError, "--reference"):
            densecorr.batch(SPHERE, self.template_landmarks, self.manifest, self.path("out"),
                            reference="nowhere")
        with self.assertRaises(TypeError):
            densecorr.batch(SPHERE, self.template_landmarks, self.manifest, self.path("out"),
                            colour="red")
        os.makedirs(self.path("mine"))
        with open(self.path("mine", "notes.txt"), "w") as f:
            f.write("the user's\n")
        with self.assertRaisesRegex(RuntimeError, "is not a densecorr batch directory"):
            densecorr.batch(SPHERE, self.template_landmarks, self.manifest, self.path("mine"))
        self.assertEqual(os.listdir(self.path("mine")), ["notes.txt"])


if __name__ == "__main__":
    import unittest

    unittest.main()
