# SPDX-License-Identifier: GPL-3.0-or-later
"""`densecorr benchmark --size small`: the table it prints and writes."""
import csv
import os
import shutil
import subprocess
import unittest

APP = os.environ["DENSECORR_APP"]
OUTPUT = os.path.join(os.environ["DENSECORR_TEST_OUTPUT"], "benchmark_small")
CASES = ["torus", "sheet_bend", "blobby", "eight", "limb_bend", "bulges",
         "limb_thick", "quadruped_sagittal", "quadruped_legs"]


class BenchmarkTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUTPUT, ignore_errors=True)
        os.makedirs(OUTPUT)
        cls.table = os.path.join(OUTPUT, "table.csv")
        cls.result = subprocess.run(
            [APP, "benchmark", "--size", "small", "--sample", "300",
             "--output", os.path.join(OUTPUT, "cases"), "--table", cls.table],
            capture_output=True, text=True)
        with open(cls.table, newline="") as f:
            cls.rows = {row["case"]: row for row in csv.DictReader(f)}

    def test_every_case_runs(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertEqual(list(self.rows), CASES)
        for name, row in self.rows.items():
            self.assertEqual(row["failure"], "", name)
            self.assertGreater(float(row["map_seconds"]), 0.0, name)
            self.assertTrue(os.path.isfile(os.path.join(
                OUTPUT, "cases", name, "evaluation", "summary.json")), name)
        # The printed table is the Markdown one, a row per case.
        self.assertIn("| case | vertices (source / target) |", self.result.stdout)
        for name in CASES:
            self.assertIn("| " + name + " |", self.result.stdout)

    def test_figures(self):
        genus = {"torus": "1", "sheet_bend": "disk", "blobby": "0", "eight": "2",
                 "limb_bend": "0", "bulges": "0", "limb_thick": "0",
                 "quadruped_sagittal": "0", "quadruped_legs": "0"}
        for name, row in self.rows.items():
            self.assertEqual(row["genus"], genus[name], name)
            # Errors over sqrt(area): the isopoints land close to their
            # place, and the map stays within Kim et al.'s 0.05 on average.
            self.assertLess(float(row["isopoint_error_mean"]), 0.005, name)
            self.assertLess(float(row["ground_truth_error_mean"]), 0.04, name)
            self.assertLessEqual(float(row["ground_truth_error_mean"]),
                                 float(row["ground_truth_error_p90"]), name)
        # The cases that meet the target (mean under 0.02, no fold) at this
        # size; limb_bend's mean is under 0.02 too, but at this size its
        # boundary transfer leaves 2 triangles folded (README, the suite).
        # The two whose proportions differ locally meet it too (bulges
        # about 0.005, limb_thick about 0.012).
        for name in ["torus", "sheet_bend", "blobby", "eight", "bulges",
                     "limb_thick"]:
            self.assertEqual(self.rows[name]["target_met"], "1", name)
            self.assertEqual(self.rows[name]["flipped"], "0", name)
        self.assertLess(float(self.rows["limb_bend"]["ground_truth_error_mean"]), 0.02)

    def test_bad_table_name_is_a_usage_error(self):
        run = subprocess.run([APP, "benchmark", "--table", "table.txt"],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 2)
        self.assertIn("--table must name a .md or a .csv file", run.stderr)


if __name__ == "__main__":
    unittest.main()
