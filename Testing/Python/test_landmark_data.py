"""Landmarks as data from Python: read from any landmark file, picked by
point id, written back; on the bundled heads a 3D Slicer markups + CSV pair
and picked points map exactly as the landmark file does."""
import json
import os
import tempfile
import unittest

import densecorr
import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

DATA = os.environ["DENSECORR_DATA"]
MESHES = os.environ["DENSECORR_CGAL_MESHES"]
HEADS = [os.path.join(DATA, "heads", name)
         for name in ("lion-head.off", "mannequin-devil.off", "heads.landmarks.json")]
SPHERES = [os.path.join(MESHES, "sphere.off"), os.path.join(MESHES, "ellipsoid.off"),
           os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")]


def points_of(poly):
    return vtk_to_numpy(poly.GetPoints().GetData()).astype(float)


def vertex_landmarks(landmark_file):
    """The file's names, per side its vertex ids, and its closed paths."""
    with open(landmark_file) as f:
        entries = json.load(f)
    names = [e["name"] for e in entries["landmarks"]]
    return (names, [[e[side]["vertex"] for e in entries["landmarks"]]
                    for side in ("source", "target")], entries.get("closed_paths", []))


def largest_difference(first, second):
    return max(float(numpy.abs(a.points - b.points).max()) for a, b in (
        (first.source_to_target, second.source_to_target),
        (first.target_to_source, second.target_to_source)))


class HeadsTest(unittest.TestCase):
    """The bundled example, mapped by its landmark file and by the same
    landmarks given otherwise."""

    @classmethod
    def setUpClass(cls):
        cls.meshes = [densecorr.read_mesh(path) for path in HEADS[:2]]
        cls.by_file = densecorr.map(*cls.meshes, HEADS[2])
        cls.names, cls.ids, _ = vertex_landmarks(HEADS[2])
        cls.scratch = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.scratch.cleanup()

    def test_picked_points_map_as_the_file_does(self):
        picked = [densecorr.picked_landmarks(mesh, ids, self.names)
                  for mesh, ids in zip(self.meshes, self.ids)]
        self.assertLessEqual(largest_difference(densecorr.map(*self.meshes, picked),
                                                self.by_file), 1e-9)

    def test_slicer_markups_and_csv_written_from_data_map_as_the_file_does(self):
        # The JSON read onto each mesh, written as a file per mesh, read back.
        files = []
        for mesh, side, name in zip(self.meshes, ("source", "target"), ("a.mrk.json", "b.csv")):
            files.append(os.path.join(self.scratch.name, name))
            densecorr.write_landmarks(files[-1], densecorr.read_landmarks(HEADS[2], mesh, side))
        with open(files[0]) as f:
            self.assertEqual(json.load(f)["markups"][0]["type"], "Fiducial")
        self.assertLessEqual(largest_difference(densecorr.map(*self.meshes, tuple(files)),
                                                self.by_file), 1e-9)


class LandmarkDataTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.meshes = [densecorr.read_mesh(path) for path in SPHERES[:2]]
        cls.names, cls.ids, cls.paths = vertex_landmarks(SPHERES[2])

    def test_reader_places_each_side_on_its_mesh(self):
        for mesh, side, ids in zip(self.meshes, ("source", "target"), self.ids):
            landmarks = densecorr.read_landmarks(SPHERES[2], mesh, side)
            self.assertTrue(numpy.array_equal(points_of(landmarks), points_of(mesh)[ids]))
            names = landmarks.GetPointData().GetAbstractArray("LandmarkName")
            self.assertEqual([names.GetValue(i) for i in range(len(ids))], self.names)
            paths = vtk_to_numpy(landmarks.GetFieldData().GetArray("ClosedPaths"))
            self.assertEqual([self.names[i] for i in paths], self.paths[0])
        with self.assertRaisesRegex(RuntimeError, 'landmark "e0": is given as a vertex'):
            densecorr.read_landmarks(SPHERES[2])

    def test_paths_typed_on_the_source_only_map_as_the_file_does(self):
        picked = [densecorr.picked_landmarks(self.meshes[0], self.ids[0], self.names,
                                             closed_paths=self.paths),
                  densecorr.picked_landmarks(self.meshes[1], self.ids[1], self.names)]
        by_file = densecorr.map(*self.meshes, SPHERES[2])
        by_data = densecorr.map(*self.meshes, picked)
        self.assertLessEqual(largest_difference(by_data, by_file), 1e-9)
        # And written as one densecorr landmark file, read back the same.
        with tempfile.TemporaryDirectory() as scratch:
            written = os.path.join(scratch, "picked.landmarks.json")
            densecorr.write_landmarks(written, *picked)
            self.assertLessEqual(largest_difference(densecorr.map(*self.meshes, written),
                                                    by_file), 1e-9)

    def test_open_paths_travel_as_data_and_through_files(self):
        slit = [self.paths[0][0], "north"]
        picked = [densecorr.picked_landmarks(self.meshes[0], self.ids[0], self.names,
                                             closed_paths=self.paths, open_paths=[slit]),
                  densecorr.picked_landmarks(self.meshes[1], self.ids[1], self.names)]
        field = picked[0].GetFieldData()
        self.assertEqual([self.names[i] for i in vtk_to_numpy(field.GetArray("OpenPaths"))], slit)
        self.assertEqual(list(vtk_to_numpy(field.GetArray("OpenPathsOffsets"))), [0, 2])
        with tempfile.TemporaryDirectory() as scratch:
            # The pair as a densecorr file: the target, drawing none, takes the slit.
            written = os.path.join(scratch, "slit.landmarks.json")
            densecorr.write_landmarks(written, *picked)
            with open(written) as f:
                entries = json.load(f)
            self.assertEqual(entries["open_paths"], [slit])
            self.assertEqual(entries["closed_paths"], self.paths)
            # One mesh's as 3D Slicer markups: the slit a "Curve", read back as data.
            markups = os.path.join(scratch, "slit.mrk.json")
            densecorr.write_landmarks(markups, picked[0])
            with open(markups) as f:
                curves = [m for m in json.load(f)["markups"] if m["type"] == "Curve"]
            self.assertEqual([[p["label"] for p in m["controlPoints"]] for m in curves], [slit])
            back = densecorr.read_landmarks(markups, self.meshes[0])
            names = back.GetPointData().GetAbstractArray("LandmarkName")
            self.assertEqual([names.GetValue(int(i))
                              for i in vtk_to_numpy(back.GetFieldData().GetArray("OpenPaths"))],
                             slit)
        with self.assertRaisesRegex(RuntimeError, 'open path 0 \\("north south"\\): starts at '
                                                  '"north", which is on no closed path'):
            densecorr.picked_landmarks(self.meshes[0], self.ids[0], self.names,
                                       closed_paths=self.paths, open_paths=["north south"])

    def test_a_pair_of_densecorr_files_is_read_onto_the_meshes(self):
        # The source side of the first, the target side of the second: their
        # vertex locations need the meshes, which the job has.
        by_files = densecorr.map(*self.meshes, (SPHERES[2], SPHERES[2]))
        self.assertLessEqual(largest_difference(by_files, densecorr.map(*self.meshes, SPHERES[2])),
                             1e-9)

    def test_cut_and_the_evaluators_seed_take_landmarks_as_data(self):
        landmarks = densecorr.read_landmarks(SPHERES[2], self.meshes[0], "source")
        by_file, _ = densecorr.cut(self.meshes[0], SPHERES[2])
        by_data, _ = densecorr.cut(self.meshes[0], landmarks)
        self.assertTrue(numpy.array_equal(points_of(by_file), points_of(by_data)))
        result = densecorr.map(*self.meshes, SPHERES[2])
        seeds = []
        for use_port in (False, True):
            evaluator = densecorr.vtkDCIsopointEvaluator()
            evaluator.SetInputData(0, result.source_to_target.mesh)
            evaluator.SetInputData(1, result.target_to_source.mesh)
            evaluator.SetSeedLandmark("north")
            if use_port:
                evaluator.SetSourceLandmarksData(landmarks)
            else:
                evaluator.SetLandmarkFileName(SPHERES[2])
            evaluator.Update()
            self.assertEqual(evaluator.GetLastError(), "")
            seeds.append(vtk_to_numpy(evaluator.GetOutput(0).GetFieldData().GetArray("SeedPoint")))
        self.assertTrue(numpy.array_equal(*seeds))
        self.assertTrue(numpy.array_equal(seeds[0].ravel(), points_of(self.meshes[0])[70]))

    def test_bad_landmark_data_names_what_is_wrong(self):
        unnamed = vtkPolyData()
        unnamed.SetPoints(vtkPoints())
        unnamed.GetPoints().InsertNextPoint(0, 0, 1)
        with self.assertRaisesRegex(RuntimeError, "the landmarks on input 2: has no point array "
                                                  "'LandmarkName'"):
            densecorr.map(*self.meshes, (unnamed, unnamed))
        picked = densecorr.picked_landmarks(self.meshes[1], self.ids[1][:3], self.names[:3])
        with self.assertRaisesRegex(RuntimeError, 'input 3 \\(target\\): has no landmarks "e3", '
                                                  '"e4", "north", "south"'):
            densecorr.map(*self.meshes, (densecorr.picked_landmarks(self.meshes[0], self.ids[0],
                                                                    self.names), picked))
        with self.assertRaisesRegex(ValueError, "must be \\(source, target\\), not 3 items"):
            densecorr.map(*self.meshes, (picked, picked, picked))
        job = densecorr.dense_correspondence(*self.meshes, SPHERES[2])
        job.SetSourceLandmarksData(picked)
        with self.assertRaisesRegex(RuntimeError, "the source mesh's landmarks are connected "
                                                  "\\(input 2\\), the target mesh's are not"):
            densecorr.pipeline._run(job)


if __name__ == "__main__":
    unittest.main()
