"""Outputs appear whole or not at all, and nothing of the user's is lost:
existing directories, killed runs, signals, full disks, unwritable places."""
import json
import os
import resource
import signal
import subprocess
import time
import unittest

from hostile import (APP, HEADS, ScratchTest, leftovers, map_spheres, run)

MAP_FILES = {".densecorr", "report.json", "source_to_target.vtp", "target_to_source.vtp"}


class OutputTest(ScratchTest):
    def test_a_directory_with_the_users_files_is_refused_before_any_work(self):
        mine = self.path("mine")
        os.mkdir(mine)
        with open(os.path.join(mine, "notes.txt"), "w") as f:
            f.write("keep me")
        started = time.monotonic()
        result = map_spheres(mine)
        self.assertFailsCleanly(result, "holds 'notes.txt', which densecorr did not write there")
        self.assertLess(time.monotonic() - started, 5.0)
        self.assertEqual(os.listdir(mine), ["notes.txt"])

    def test_an_empty_directory_or_a_previous_output_is_replaced(self):
        out = self.path("out")
        os.mkdir(out)
        self.assertEqual(map_spheres(out).returncode, 0)
        self.assertEqual(set(os.listdir(out)), MAP_FILES)
        with open(os.path.join(out, ".densecorr")) as f:
            self.assertEqual(json.load(f)["format"], "densecorr-output")
        before = os.stat(os.path.join(out, "report.json")).st_mtime_ns
        self.assertEqual(map_spheres(out).returncode, 0)
        self.assertEqual(set(os.listdir(out)), MAP_FILES)
        self.assertGreater(os.stat(os.path.join(out, "report.json")).st_mtime_ns, before)
        # Once the user adds a file, it is theirs: refused.
        with open(os.path.join(out, "added.txt"), "w") as f:
            f.write("mine")
        self.assertFailsCleanly(map_spheres(out), "holds 'added.txt'")
        self.assertIn("added.txt", os.listdir(out))

    def test_dot_and_a_trailing_slash_name_the_directory(self):
        out = self.path("out")
        self.assertEqual(map_spheres(out + "/").returncode, 0)
        self.assertEqual(set(os.listdir(out)), MAP_FILES)
        self.assertEqual(map_spheres(".", cwd=out).returncode, 0)
        self.assertEqual(set(os.listdir(out)), MAP_FILES)
        # The scratch directory holds `out`, which densecorr did not write there.
        self.assertFailsCleanly(map_spheres(".", cwd=self.scratch), "holds 'out'")

    def test_a_killed_runs_temporaries_are_removed_by_the_next_run(self):
        out = self.path("out")
        left = []
        for _ in range(2):
            process = subprocess.Popen([APP, "map", *HEADS[:2], "--landmarks", HEADS[2],
                                        "--output", out], stderr=subprocess.DEVNULL,
                                       stdout=subprocess.DEVNULL)
            time.sleep(1.0)
            process.kill()
            process.wait()
            # Each run removed the one before's, and left its own.
            self.assertEqual(len(leftovers(self.scratch)), 1)
            left += leftovers(self.scratch)
        self.assertNotEqual(left[0], left[1])
        self.assertEqual(map_spheres(out).returncode, 0)
        self.assertEqual(leftovers(self.scratch), [])

    def test_an_interrupt_stops_within_a_second_and_leaves_nothing(self):
        out = self.path("out")
        for sent, code in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
            process = subprocess.Popen([APP, "map", *HEADS[:2], "--landmarks", HEADS[2],
                                        "--output", out], stderr=subprocess.PIPE,
                                       stdout=subprocess.DEVNULL, text=True)
            time.sleep(1.5)
            self.assertIsNone(process.poll(), "the map ended before it was interrupted")
            process.send_signal(sent)
            sent_at = time.monotonic()
            _, stderr = process.communicate(timeout=30)
            self.assertLess(time.monotonic() - sent_at, 1.0)
            self.assertEqual(process.returncode, code, stderr)
            self.assertIn("stopped, nothing written", stderr)
            self.assertEqual(os.listdir(self.scratch), [])

    def test_a_full_disk_is_an_error_and_commits_nothing(self):
        def small_files():
            # Writes past 200 kB fail as on a full disk (EFBIG instead of ENOSPC).
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (200_000, 200_000))

        out = self.path("out")
        result = run("map", *HEADS[:2], "--landmarks", HEADS[2], "--output", out,
                     preexec_fn=small_files)
        self.assertFailsCleanly(result, "could not be written (File too large)")
        self.assertIn(os.path.join(out, ""), result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_a_really_full_disk_is_an_error_and_commits_nothing(self):
        disk = self.path("disk")
        os.mkdir(disk)
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", disk],
                                 capture_output=True)
        if mounted.returncode != 0:
            self.skipTest("no 1 MB file system could be mounted here (needs root): the "
                          "RLIMIT_FSIZE test stands for it")
        try:
            out = os.path.join(disk, "out")
            result = run("map", *HEADS[:2], "--landmarks", HEADS[2], "--output", out)
            self.assertFailsCleanly(result, "could not be written (No space left on device)")
            self.assertEqual(os.listdir(disk), [])
        finally:
            subprocess.run(["umount", disk], check=True)

    def test_an_unwritable_directory_is_named(self):
        locked = self.path("locked")
        os.mkdir(locked, 0o555)
        os.chmod(self.scratch, 0o755)
        # Root may write anywhere: the run is made as nobody then, where nobody
        # can reach the app (not when the tree lies in a directory of root's alone).
        as_user = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] \
            if os.geteuid() == 0 else []
        if as_user and subprocess.run(as_user + [APP, "map", "--help"],
                                      capture_output=True).returncode != 0:
            self.skipTest("user nobody cannot run " + APP + " from this directory")
        result = subprocess.run(as_user + [APP, "map", *HEADS[:2], "--landmarks", HEADS[2],
                                           "--output", os.path.join(locked, "out")],
                                capture_output=True, text=True, timeout=60)
        self.assertFailsCleanly(result, "cannot write in the directory " + locked,
                                "(Permission denied)")


if __name__ == "__main__":
    unittest.main()
