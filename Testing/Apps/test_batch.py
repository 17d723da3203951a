"""densecorr batch: a template (the sphere) mapped to targets made from it
by known warps, each at its own pose: every target mapped close to the
truth, the template cut and flattened once, a failing target reported while
the others go on, a rerun resuming, and the shape model's first mode the
generating warp's direction."""
import csv
import json
import math
import os
import shutil
import subprocess

from batch_targets import BatchTargets, cosine, mapped_images, read_points, warped
from hostile import APP, SPHERE, run


class BatchTest(BatchTargets):
    def batch(self, *extra):
        return run("batch", SPHERE, "--landmarks", self.template_landmarks, "--targets", self.manifest,
                   "--output", self.path("out"), *extra)

    def table(self):
        with open(self.path("out", "batch.csv")) as f:
            return {row["id"]: row for row in csv.DictReader(f)}

    def test_maps_every_target_reuses_the_template_and_goes_on_past_a_failure(self):
        result = self.batch()
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn('targets.csv:5 (t3): ', result.stderr)
        self.assertIn('has no landmark "south"', result.stderr)
        table = self.table()
        self.assertEqual([table[t]["status"] for t in sorted(table)],
                         ["mapped", "mapped", "mapped", "failed", "mapped"])
        self.assertFalse(os.path.exists(self.path("out", "t3")))
        for name in ("t0", "t1", "t2", "t4"):
            images = mapped_images(self.path("out", name, "source_to_target.vtp"))
            error = sum(math.dist(a, b) for a, b in zip(images, self.truth[name])) / len(images)
            # The sphere's radius is 0.5: within 8% of it, on a warp that
            # stretches by up to 35% (measured: 0.008 to 0.031).
            self.assertLess(error, 0.04, name)
            with open(self.path("out", name, "report.json")) as f:
                self.assertEqual(json.load(f)["flipped_triangles"], {"source": 0, "target": 0})
        # The template's cut and flattening ran for the first target only.
        first = float(table["t0"]["template_seconds"])
        self.assertGreater(first, 0.0)
        for name in ("t1", "t2", "t4"):
            self.assertLess(float(table[name]["template_seconds"]), 0.1 * first, name)
        with open(self.path("out", "batch_summary.json")) as f:
            summary = json.load(f)
        self.assertEqual((summary["mapped"], summary["failed"], summary["template_reused_by"]),
                         (4, 1, 3))
        self.assertGreater(summary["saved_seconds"], 2.5 * first)

    def test_a_rerun_resumes_and_the_shape_model_finds_the_warp(self):
        self.batch()
        shutil.rmtree(self.path("out", "t1"))  # as if the run had stopped before it
        with open(self.path("out", "t4", "report.json"), "w") as f:
            f.write("{ not a report")  # a damaged output is made again
        os.replace(self.path("t0.landmarks.json"), self.path("t3.landmarks.json"))
        result = self.batch("--shape-model")
        self.assertEqual(result.returncode, 0, result.stderr)
        table = self.table()
        self.assertEqual([table[t]["status"] for t in sorted(table)],
                         ["done earlier", "mapped", "done earlier", "mapped", "mapped"])
        for variant in ("rigid", "similarity"):
            model = self.path("out", "shape_model", variant)
            _, mean = read_points(os.path.join(model, "mean.vtp"))
            _, minus = read_points(os.path.join(model, "mode_1_minus_2sd.vtp"))
            _, plus = read_points(os.path.join(model, "mode_1_plus_2sd.vtp"))
            mode = [b - a for p, q in zip(minus, plus) for a, b in zip(p, q)]
            centre = [sum(p[k] for p in mean) / len(mean) for k in range(3)]
            warp = [d for p in mean for d in warped([p[k] - centre[k] for k in range(3)], 1.0)]
            warp = [w - m for w, m in zip(warp, [c for p in mean for c in
                                                   [p[k] - centre[k] for k in range(3)]])]
            self.assertGreater(abs(cosine(mode, warp)), 0.95, variant)
            with open(os.path.join(model, "scores.csv")) as f:
                scores = {row["id"]: float(row["mode_1"]) for row in csv.DictReader(f)}
            order = sorted(scores, key=scores.get)
            self.assertIn(order, (["t0", "t1", "t2", "t3", "t4"], ["t4", "t3", "t2", "t1", "t0"]))

    def test_bad_batches_name_what_is_wrong_and_touch_nothing(self):
        os.makedirs(self.path("out"))
        with open(self.path("out", "notes.txt"), "w") as f:
            f.write("the user's\n")
        result = self.batch()
        self.assertFailsCleanly(result, "is not a densecorr batch directory")
        self.assertEqual(os.listdir(self.path("out")), ["notes.txt"])
        with open(self.manifest, "a") as f:
            f.write("t0.off,t0.landmarks.json,t0\n")
        result = self.batch()
        self.assertFailsCleanly(result, 'targets.csv:7: the id "t0" is', "targets.csv:2's too")
        result = self.batch("--pictures")
        self.assertFailsCleanly(result, "--pictures draws the shape model's modes", code=2)

    def test_two_mpi_ranks_map_as_one_does(self):
        mpirun = shutil.which("mpirun")
        if not mpirun:
            self.skipTest("no mpirun")
        self.batch()
        os.rename(self.path("out"), self.path("one"))
        result = subprocess.run(
            [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", APP, "batch", SPHERE,
             "--landmarks", self.template_landmarks, "--targets", self.manifest,
             "--output", self.path("out")], capture_output=True, text=True, timeout=120)
        if "built without MPI" in result.stderr:
            self.skipTest("densecorr was built without MPI")
        self.assertIn("[rank 1]", result.stdout, result.stderr)
        self.assertIn("4 mapped, 0 done earlier, 1 failed", result.stdout)
        with open(self.path("out", "batch.csv")) as f:
            statuses = {row["id"]: row["status"] for row in csv.DictReader(f)}
        self.assertEqual(statuses, {"t0": "mapped", "t1": "mapped", "t2": "mapped",
                                    "t3": "failed", "t4": "mapped"})
        for name in ("t0", "t1", "t2", "t4"):
            one = mapped_images(self.path("one", name, "source_to_target.vtp"))
            two = mapped_images(self.path("out", name, "source_to_target.vtp"))
            self.assertLessEqual(max(math.dist(a, b) for a, b in zip(one, two)), 1e-9, name)
