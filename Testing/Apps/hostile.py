"""What the densecorr app's tests share: the app, small real inputs, runs."""
import os
import subprocess
import tempfile
import unittest

APP = os.environ["DENSECORR_APP"]
MESHES = os.environ["DENSECORR_CGAL_MESHES"]
DATA = os.environ["DENSECORR_DATA"]
SPHERE = os.path.join(MESHES, "sphere.off")
ELLIPSOID = os.path.join(MESHES, "ellipsoid.off")
SPHERE_LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"],
                                "sphere_ellipsoid.landmarks.json")
HEADS = [os.path.join(DATA, "heads", name) for name in
         ("lion-head.off", "mannequin-devil.off", "heads.landmarks.json")]


def run(*args, **kwargs):
    """densecorr with `args`; a run that hangs fails the test (60 s)."""
    return subprocess.run([APP, *args], capture_output=True, text=True, timeout=60, **kwargs)


def map_spheres(output, *extra, **kwargs):
    return run("map", SPHERE, ELLIPSOID, "--landmarks", SPHERE_LANDMARKS, "--output", output,
               *extra, **kwargs)


def leftovers(directory):
    """densecorr's temporaries in `directory`."""
    return sorted(name for name in os.listdir(directory) if ".densecorr-" in name)


class ScratchTest(unittest.TestCase):
    """A test with a scratch directory of its own."""

    def setUp(self):
        self._scratch = tempfile.TemporaryDirectory(dir=os.environ["DENSECORR_TEST_OUTPUT"])
        self.scratch = self._scratch.name

    def tearDown(self):
        self._scratch.cleanup()

    def path(self, *names):
        return os.path.join(self.scratch, *names)

    def assertFailsCleanly(self, result, *fragments, code=1):
        """Exit `code`, each fragment in the message, and no temporaries left."""
        self.assertEqual(result.returncode, code, result.stdout + result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        self.assertEqual(leftovers(self.scratch), [])
