"""Every stage parameter from Python (issue 12): densecorr.map_pair and
densecorr.dense_correspondence take the composite's properties as snake_case
keywords and they reach the stages; densecorr.cut takes the cutter's."""
import json
import os
import unittest

import densecorr
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE_MAX

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
TESTING_DATA = os.environ["DENSECORR_TESTING_DATA"]
PAIR_LANDMARKS = os.path.join(TESTING_DATA, "sphere_ellipsoid.landmarks.json")
SPHERE_LANDMARKS = os.path.join(TESTING_DATA, "sphere.landmarks.json")
Job = densecorr.vtkDCDenseCorrespondence
Cutter = densecorr.vtkDCPathCutter
Transfer = densecorr.vtkDCBoundaryTransfer

# Every keyword with a value other than its default, and the getter of the
# composite and of its stages that must show it.
CHANGED = {
    "geodesic_method": ("edge-dijkstra", "GetGeodesicMethod", Cutter.EDGE_DIJKSTRA,
                        (Job.CUT_SOURCE, Job.CUT_TARGET)),
    "allow_non_disk_parts": (True, "GetAllowNonDiskParts", True, (Job.CUT_SOURCE, Job.CUT_TARGET)),
    "fill_holes": (False, "GetFillHoles", False, (Job.CUT_SOURCE, Job.CUT_TARGET)),
    "automatic_slits": (False, "GetAutomaticSlits", False, ()),
    "snap": (0.05, "GetSnap", 0.05, (Job.CUT_SOURCE, Job.CUT_TARGET)),
    "maximum_iterations": (0, "GetMaximumIterations", 0, (Job.FLATTEN_SOURCE, Job.FLATTEN_TARGET)),
    "minimum_angle": (5.0, "GetMinimumAngle", 5.0, (Job.FLATTEN_SOURCE, Job.FLATTEN_TARGET)),
    "maximum_angle": (170.0, "GetMaximumAngle", 170.0, (Job.FLATTEN_SOURCE, Job.FLATTEN_TARGET)),
    "reference": ("source", "GetReference", Transfer.SOURCE, (Job.BOUNDARY_TRANSFER,)),
    "maximum_steps": (777, "GetMaximumSteps", 777, (Job.CAGE_DEFORMATION,)),
    "refine": (True, "GetRefine", True, ()),
    "refinement_maximum_iterations": (7, "GetRefinementMaximumIterations", 7, ()),
    "refinement_relative_decrease": (0.25, "GetRefinementRelativeDecrease", 0.25, ()),
    "outside_tolerance": (0.5, "GetOutsideTolerance", 0.5, (Job.EXTRACTION,)),
}


def spheres():
    return (densecorr.read_mesh(os.path.join(MESHES, "sphere.off")),
            densecorr.read_mesh(os.path.join(MESHES, "ellipsoid.off")))


class ParametersTest(unittest.TestCase):
    def test_defaults_are_the_composites(self):
        job = densecorr.dense_correspondence(*spheres(), PAIR_LANDMARKS)
        fresh = Job()
        for _, getter, _, _ in CHANGED.values():
            self.assertEqual(getattr(job, getter)(), getattr(fresh, getter)(), getter)
        self.assertEqual(job.GetOutsideTolerance(), VTK_DOUBLE_MAX)

    def test_every_keyword_reaches_its_stages(self):
        keywords = {name: value for name, (value, _, _, _) in CHANGED.items()}
        forward, backward, job = densecorr.map_pair(*spheres(), PAIR_LANDMARKS, **keywords)
        self.assertEqual(forward.GetNumberOfPoints(), 162)
        self.assertEqual(backward.GetNumberOfPoints(), 162)
        for name, (_, getter, expected, stages) in CHANGED.items():
            self.assertEqual(getattr(job, getter)(), expected, name)
            for stage in stages:
                self.assertEqual(getattr(job.GetStage(stage), getter)(), expected,
                                 "%s in %s" % (name, job.GetStageName(stage)))
        # ... and act there: no ABF++ iteration (so no part converged), the
        # source's boundaries.
        for flat in (job.GetFlatSource(), job.GetFlatTarget()):
            field = flat.GetFieldData()
            self.assertEqual(vtk_to_numpy(field.GetArray("PartIterations")).tolist(), [0, 0])
            self.assertEqual(vtk_to_numpy(field.GetArray("PartConverged")).tolist(), [0, 0])
        gave = vtk_to_numpy(job.GetAlignedSource().GetFieldData().GetArray("PartGaveBoundary"))
        self.assertEqual(gave.tolist(), [1, 1])
        # The refinement's keywords reach the refiner under its own names, and it ran.
        refiner = job.GetStage(Job.MAP_REFINEMENT)
        self.assertEqual(refiner.GetMaximumIterations(), 7)
        self.assertEqual(refiner.GetRelativeDecrease(), 0.25)
        refined = job.GetAlignedSource().GetFieldData().GetArray("PartRefinementIterations")
        self.assertIsNotNone(refined)
        self.assertLessEqual(max(vtk_to_numpy(refined).tolist()), 7)

    def test_enum_values_as_constants_and_underscores(self):
        job = densecorr.dense_correspondence(*spheres(), PAIR_LANDMARKS,
                                             geodesic_method=Cutter.EDGE_DIJKSTRA,
                                             reference="lower_distortion")
        self.assertEqual(job.GetGeodesicMethod(), Cutter.EDGE_DIJKSTRA)
        self.assertEqual(job.GetReference(), Transfer.LOWER_DISTORTION)
        job = densecorr.dense_correspondence(*spheres(), PAIR_LANDMARKS, reference="target",
                                             geodesic_method="edge_dijkstra")
        self.assertEqual(job.GetReference(), Transfer.TARGET)
        self.assertEqual(job.GetGeodesicMethod(), Cutter.EDGE_DIJKSTRA)

    def test_bad_values_name_the_keyword(self):
        meshes = spheres()
        for keyword, value, fragment in [
                ("geodesic_method", "dijkstra", "'smooth', 'edge-dijkstra'"),
                ("reference", "lower", "'lower-distortion', 'source', 'target'"),
                ("reference", 7, "not 7"),
                ("snap", 0.5, "from 0.0 to 0.3"),
                ("maximum_iterations", -1, "from 0 to 1000"),
                ("maximum_iterations", 2.5, "an integer"),
                ("refinement_maximum_iterations", 0, "from 1 to 1000"),
                ("refinement_maximum_iterations", 2.5, "an integer"),
                ("refinement_relative_decrease", 1.5, "from 0.0 to 1.0"),
                ("minimum_angle", 61, "from 0.0 to 60.0"),
                ("maximum_angle", 59, "from 60.0 to 180.0"),
                ("maximum_steps", 0, "from 1 to 1000000"),
                ("outside_tolerance", -1.0, "outside_tolerance")]:
            with self.subTest(keyword=keyword, value=value):
                with self.assertRaises(ValueError) as raised:
                    densecorr.dense_correspondence(*meshes, PAIR_LANDMARKS, **{keyword: value})
                self.assertIn(keyword, str(raised.exception))
                self.assertIn(fragment, str(raised.exception))
        with self.assertRaises(TypeError):
            densecorr.map_pair(*meshes, PAIR_LANDMARKS, max_iterations=3)

    def test_cut_takes_the_cutters_parameters(self):
        mesh = densecorr.read_mesh(os.path.join(MESHES, "sphere.off"))
        _, smooth = densecorr.cut(mesh, SPHERE_LANDMARKS)
        _, edges = densecorr.cut(mesh, SPHERE_LANDMARKS, geodesic_method="edge-dijkstra")
        length = lambda paths: float(vtk_to_numpy(paths.GetCellData().GetArray("Length")).sum())
        # Paths along edges zig-zag: longer than the smooth geodesics.
        self.assertGreater(length(edges), length(smooth) * 1.001)
        # A landmark a tenth (barycentric) from vertex 70: a new point unless
        # snapped onto the vertex.
        cell = next(c for c in range(mesh.GetNumberOfCells())
                    if mesh.GetCell(c).GetPointId(0) == 70)
        with open(SPHERE_LANDMARKS) as f:
            landmarks = json.load(f)
        for landmark in landmarks["landmarks"]:
            if landmark["name"] == "north":
                landmark["source"] = {"face": cell, "barycentric": [0.9, 0.05, 0.05]}
        near = os.path.join(os.environ["DENSECORR_TEST_OUTPUT"], "near_vertex.landmarks.json")
        with open(near, "w") as f:
            json.dump(landmarks, f)
        split, _ = densecorr.cut(mesh, near, snap=0.0)
        snapped, _ = densecorr.cut(mesh, near, snap=0.3)
        self.assertEqual(split.GetNumberOfPoints(), snapped.GetNumberOfPoints() + 1)
        with self.assertRaises(ValueError) as raised:
            densecorr.cut(mesh, near, snap=0.31)
        self.assertIn("snap", str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            densecorr.cut(mesh, near, geodesic_method="exact")
        self.assertIn("geodesic_method", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
