"""Cancelling a map from Python: AbortExecuteOn() from a progress observer,
as ParaView's abort does, stops vtkDCDenseCorrespondence in the stage that
runs, with empty outputs and a LastError that says it was cancelled."""
import os
import time
import unittest

import densecorr
from vtkmodules.vtkCommonCore import vtkCommand

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")


class CancelTest(unittest.TestCase):
    def make_job(self):
        job = densecorr.vtkDCDenseCorrespondence()
        job.SetSourceData(densecorr.read_mesh(os.path.join(MESHES, "sphere.off")))
        job.SetTargetData(densecorr.read_mesh(os.path.join(MESHES, "ellipsoid.off")))
        job.SetLandmarkFileName(LANDMARKS)
        return job

    def test_abort_in_the_flattening_stops_the_map(self):
        job = self.make_job()
        # The source's flattening in its own stage: with automatic slits it
        # runs inside cut source's share, to decide them.
        job.SetAutomaticSlits(False)
        state = {"requested": None, "after": []}

        def on_progress(caller, event):
            progress = caller.GetProgress()
            if state["requested"] is not None:
                state["after"].append(progress)
            elif progress >= 0.3:  # inside "flatten source" (0.16 .. 0.46)
                state["requested"] = time.monotonic()
                caller.AbortExecuteOn()

        job.AddObserver(vtkCommand.ProgressEvent, on_progress)
        job.Update()
        self.assertIsNotNone(state["requested"])
        latency = time.monotonic() - state["requested"]
        print(f"\nfrom the abort request to the end of Update: {latency:.4f} s")
        self.assertIn("cancelled", job.GetLastError())
        self.assertTrue(job.GetLastUpdateCancelled())
        self.assertEqual(job.GetSourceOutput().GetNumberOfPoints(), 0)
        self.assertEqual(job.GetTargetOutput().GetNumberOfPoints(), 0)
        # No stage after the one aborted ran: no stage reached its time.
        for stage in range(3, job.NUMBER_OF_STAGES):
            self.assertEqual(job.GetStageSeconds(stage), 0.0, job.GetStageName(stage))
        # Only the executives' end events followed the request: the aborted
        # stage's (its share of the progress, full) and the map's (1.0).
        self.assertLessEqual(len(state["after"]), 2, state["after"])

        # Run again, the map is made in full.
        job.RemoveAllObservers()
        job.Modified()
        job.Update()
        self.assertEqual(job.GetLastError(), "")
        self.assertGreater(job.GetSourceOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main()
