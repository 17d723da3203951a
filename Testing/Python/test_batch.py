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

    def test_two_pvbatch_ranks_map_as_the_command_does(self):
        mpirun, pvbatch = shutil.which("mpirun"), shutil.which("pvbatch")
        if not mpirun or not pvbatch:
            self.skipTest("no mpirun or no pvbatch")
        self.command_batch("command")
        script = self.path("batch.py")
        with open(script, "w") as f:
            f.write("import json, densecorr\n"
                    "from paraview import servermanager\n"
                    "summary = densecorr.batch(%r, %r, %r, %r)\n"
                    "rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()\n"
                    "with open(%r %% rank, 'w') as f:\n"
                    "    json.dump([summary['mapped'], summary['failed']], f)\n"
                    % (SPHERE, self.template_landmarks, self.manifest, self.path("pvbatch"),
                       self.path("summary_%d.json")))
        result = subprocess.run(
            [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvbatch, "--mpi",
             "--symmetric", "--force-offscreen-rendering", script],
            capture_output=True, text=True, timeout=180)
        if "built without MPI" in result.stderr:
            self.skipTest("densecorr was built without MPI")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("[rank 1]", result.stdout)
        # Every rank returns the summary that rank 0 wrote.
        for rank in (0, 1):
            with open(self.path("summary_%d.json" % rank)) as f:
                self.assertEqual(json.load(f), [4, 1], rank)
        self.assertMapsAsTheCommand("pvbatch")
        with open(self.path("pvbatch", "batch_summary.json")) as f:
            self.assertEqual(json.load(f)["failed"], 1)

    def test_two_python_ranks_run_two_batches(self):
        # MPI is joined once per process: a second batch in the same ranks
        # (here, the resume of the first) must find it still there.
        mpirun = shutil.which("mpirun")
        if not mpirun:
            self.skipTest("no mpirun")
        script = self.path("twice.py")
        with open(script, "w") as f:
            f.write("import json, os, densecorr\n"
                    "arguments = (%r, %r, %r, %r)\n"
                    "first = densecorr.batch(*arguments)\n"
                    "second = densecorr.batch(*arguments)\n"
                    "with open(%r %% os.environ['OMPI_COMM_WORLD_RANK'], 'w') as f:\n"
                    "    json.dump([first['mapped'], second['done_earlier']], f)\n"
                    % (SPHERE, self.template_landmarks, self.manifest, self.path("twice"),
                       self.path("batches_%s.json")))
        result = subprocess.run(
            [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", sys.executable, script],
            capture_output=True, text=True, timeout=120)
        if "built without MPI" in result.stderr:
            self.skipTest("densecorr was built without MPI")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("[rank 1]", result.stdout)
        for rank in (0, 1):
            with open(self.path("batches_%d.json" % rank)) as f:
                self.assertEqual(json.load(f), [4, 4], rank)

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
