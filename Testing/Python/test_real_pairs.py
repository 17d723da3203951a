"""densecorr map on real meshes (CGAL's demo meshes) with hand-written landmarks.

The hand case: CGAL's hand (1197 vertices) against a copy refined 64 times
(linear subdivision, three times: 76k vertices, the original vertices first,
in their order) and then bent and twisted smoothly, so that the true map of
source vertex i is target vertex i. One closed path round the wrist cuts both
into the hand and the forearm's stump (a part without interior landmarks);
the hand part holds 80 interior landmarks.
"""
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

APP = os.environ["DENSECORR_APP"]
MESHES = os.environ["DENSECORR_CGAL_MESHES"]
TESTING_DATA = os.environ["DENSECORR_TESTING_DATA"]
BUNDLED_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")


def read_off(path):
    """The points and triangles of an OFF file (polygons as fans)."""
    with open(path) as f:
        tokens = " ".join(line.split("#")[0] for line in f).split()
    assert tokens[0].endswith("OFF")
    point_count, face_count = int(tokens[1]), int(tokens[2])
    at = 4
    points = [tuple(float(x) for x in tokens[at + 3 * i:at + 3 * i + 3]) for i in range(point_count)]
    at += 3 * point_count
    triangles = []
    for _ in range(face_count):
        n = int(tokens[at])
        corners = [int(x) for x in tokens[at + 1:at + 1 + n]]
        at += 1 + n
        triangles += [(corners[0], corners[k], corners[k + 1]) for k in range(1, n - 1)]
    return points, triangles


def bend(point):
    """A smooth change of pose along the hand's long axis (z in [-0.5, 0.5]):
    a twist of up to 0.5 rad about it and a sideways bend."""
    x, y, z = point
    s = z + 0.5
    angle = 0.5 * s
    c, t = math.cos(angle), math.sin(angle)
    return (c * x - t * y + 0.25 * s * s, t * x + c * y, z)


def resampled_hand(hand_off, output_vtp):
    """Writes the refined, bent hand; returns its point count."""
    points, triangles = read_off(hand_off)
    mesh = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetDataTypeToDouble()
    for p in points:
        vtk_points.InsertNextPoint(p)
    mesh.SetPoints(vtk_points)
    cells = vtkCellArray()
    for t in triangles:
        cells.InsertNextCell(3, t)
    mesh.SetPolys(cells)
    refine = vtkLinearSubdivisionFilter()
    refine.SetInputData(mesh)
    refine.SetNumberOfSubdivisions(3)
    refine.Update()
    refined = refine.GetOutput()
    moved = vtkPoints()
    moved.SetDataTypeToDouble()
    for i in range(refined.GetNumberOfPoints()):
        # The first points are the original ones; keep their exact coordinates.
        p = points[i] if i < len(points) else refined.GetPoint(i)
        moved.InsertNextPoint(bend(p))
    refined.SetPoints(moved)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(output_vtp)
    writer.SetInputData(refined)
    writer.SetDataModeToBinary()
    assert writer.Write() == 1
    return refined.GetNumberOfPoints()


def punched_copy(path, centres, radius, output):
    """Writes the mesh of `path` without the triangles whose centre lies
    within `radius` (a fraction of the bounding box's diagonal) of each of
    the points `centres`, as a scan leaves holes; returns its triangle count."""
    points, triangles = read_off(path)
    diagonal = distance(*[[f(p[k] for p in points) for k in range(3)] for f in (min, max)])
    kept = [t for t in triangles
            if all(distance([sum(points[i][k] for i in t) / 3 for k in range(3)], points[c])
                   > radius * diagonal for c in centres)]
    with open(output, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(kept)))
        f.writelines("%r %r %r\n" % p for p in points)
        f.writelines("3 %d %d %d\n" % t for t in kept)
    return len(kept)


def with_debris(path, output):
    """Writes the mesh of `path` with a small loose octahedron beside it, as
    a scan picks up; returns the counts of the original points and triangles."""
    points, triangles = read_off(path)
    corner = [max(p[k] for p in points) + 0.05 for k in range(3)]
    octahedron = [tuple(corner[k] + 0.02 * d * (k == axis) for k in range(3))
                  for axis in range(3) for d in (1, -1)]
    n = len(points)
    faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    with open(output, "w") as f:
        f.write("OFF\n%d %d 0\n" % (n + 6, len(triangles) + 8))
        f.writelines("%r %r %r\n" % p for p in points + octahedron)
        f.writelines("3 %d %d %d\n" % t for t in triangles)
        f.writelines("3 %d %d %d\n" % tuple(n + i for i in t) for t in faces)
    return n, len(triangles)


def with_flat_triangles(path, triangles, output):
    """Writes the mesh of `path` with each of `triangles` made flat (its
    third corner moved onto the middle of the opposite edge), as marching
    cubes leaves some where it puts two points at one place."""
    points, faces = read_off(path)
    for t in triangles:
        a, b, c = faces[t]
        points[c] = tuple((points[a][k] + points[b][k]) / 2 for k in range(3))
    with open(output, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        f.writelines("%r %r %r\n" % p for p in points)
        f.writelines("3 %d %d %d\n" % t for t in faces)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def distance(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5


def round_trip(forward, backward, source_points, target_triangles):
    """Mean and 99th percentile of the distance from each source vertex to
    its image under source -> target -> source."""
    backward_images = backward.GetPointData().GetArray("SourcePoint")
    cells = forward.GetPointData().GetArray("TargetCellId")
    weights = forward.GetPointData().GetArray("TargetBarycentric")
    distances = []
    for i in range(len(source_points)):
        corners = target_triangles[int(cells.GetTuple1(i))]
        w = weights.GetTuple3(i)
        back = [sum(w[k] * backward_images.GetTuple3(corners[k])[j] for k in range(3)) for j in range(3)]
        distances.append(distance(back, source_points[i]))
    distances.sort()
    mean, p99 = sum(distances) / len(distances), distances[int(0.99 * len(distances))]
    print("round trip: mean %.2e, p99 %.2e, max %.2e" % (mean, p99, distances[-1]))
    return mean, p99


class RealPairTest(unittest.TestCase):
    def setUp(self):
        self.scratch = tempfile.mkdtemp(dir=os.environ["DENSECORR_TEST_OUTPUT"])

    def tearDown(self):
        shutil.rmtree(self.scratch)

    def map(self, source, target, landmarks, *options):
        output = os.path.join(self.scratch, "map")
        result = subprocess.run([APP, "map", source, target, "--landmarks", landmarks,
                                 "--output", output, *options], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.warnings = result.stderr
        with open(os.path.join(output, "report.json")) as f:
            report = json.load(f)
        return (read(os.path.join(output, "source_to_target.vtp")),
                read(os.path.join(output, "target_to_source.vtp")), report)

    def assertNothingFolds(self, report):
        self.assertEqual(report["flipped_triangles"], {"source": 0, "target": 0})
        for part in report["parts"]:
            self.assertEqual(part["boundary_transfer"]["flipped"], 0)
            self.assertEqual(part["cage"]["flipped"], 0)
            self.assertLess(part["cage"]["landmark_residual_after"], 1e-9)

    def assertLandmarksMeet(self, forward, landmarks, target_points, tolerance):
        """Each source landmark (a vertex) maps to its partner's position."""
        with open(landmarks) as f:
            entries = json.load(f)["landmarks"]
        images = forward.GetPointData().GetArray("TargetPoint")
        worst = max(distance(images.GetTuple3(e["source"]["vertex"]),
                             target_points[e["target"]["vertex"]]) for e in entries)
        print("landmarks: worst distance to the partner %.2e" % worst)
        self.assertLess(worst, tolerance)

    def test_hand_against_refined_bent_copy(self):
        hand = os.path.join(MESHES, "hand.off")
        target = os.path.join(self.scratch, "hand_refined_bent.vtp")
        target_count = resampled_hand(hand, target)
        self.assertGreater(target_count, 70000)
        landmarks = os.path.join(TESTING_DATA, "hand_resampled.landmarks.json")
        forward, backward, report = self.map(hand, target, landmarks)
        source_points, _ = read_off(hand)
        target_mesh = read(target)
        target_points = [target_mesh.GetPoint(i) for i in range(target_mesh.GetNumberOfPoints())]

        self.assertEqual(report["flipped_triangles"], {"source": 0, "target": 0})
        self.assertCommonDisksWarned(report)
        self.assertEqual(len(report["parts"]), 2)
        # The 80 landmarks off the wrist are inside one part, but for those
        # that the automatic slits to the shrunk fingertips run through.
        slit = {name for path in report["automatic_open_paths"] for name in path[1:]}
        interior = sorted(part["cage"]["interior_landmarks"] for part in report["parts"])
        self.assertEqual(interior, [0, 80 - len(slit)])
        for part in report["parts"]:
            self.assertEqual(part["boundary_transfer"]["flipped"], 0)
            self.assertEqual(part["cage"]["flipped"], 0)
            self.assertLess(part["cage"]["landmark_residual_after"], 1e-9)
        self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)

        # Against the truth (source vertex i is target vertex i), in units of
        # the hand's size (its long axis is 1).
        images = forward.GetPointData().GetArray("TargetPoint")
        errors = sorted(distance(images.GetTuple3(i), target_points[i]) for i in range(len(source_points)))
        mean = sum(errors) / len(errors)
        print("hand: distance to the true image: mean %.4f, p90 %.4f, max %.4f"
              % (mean, errors[int(0.9 * len(errors))], errors[-1]))
        self.assertLess(mean, 0.02)
        self.assertLess(errors[int(0.9 * len(errors))], 0.04)

        # Both directions agree: a source vertex carried to the target and
        # back lands near itself (the backward map read at the forward image).
        backward_images = backward.GetPointData().GetArray("SourcePoint")
        cells = forward.GetPointData().GetArray("TargetCellId")
        weights = forward.GetPointData().GetArray("TargetBarycentric")
        round_trip = []
        for i in range(len(source_points)):
            cell = target_mesh.GetCell(int(cells.GetTuple1(i)))
            w = weights.GetTuple3(i)
            back = [sum(w[k] * backward_images.GetTuple3(cell.GetPointId(k))[j] for k in range(3))
                    for j in range(3)]
            round_trip.append(distance(back, source_points[i]))
        round_trip.sort()
        print("hand: round trip: mean %.2e, max %.2e"
              % (sum(round_trip) / len(round_trip), round_trip[-1]))
        self.assertLess(round_trip[int(0.99 * len(round_trip))], 0.01)

    def test_bear_against_bear_in_another_pose(self):
        # bear stands with its arms out; bear_bis walks, one paw forward and
        # one foot raised. One path through the head's top, the paws and the
        # feet; the nose is the only interior landmark, so the back has none.
        source = os.path.join(MESHES, "bear.off")
        target = os.path.join(MESHES, "bear_bis.off")
        landmarks = os.path.join(TESTING_DATA, "bear_bear_bis.landmarks.json")
        forward, backward, report = self.map(source, target, landmarks)
        target_points, target_triangles = read_off(target)
        source_points, _ = read_off(source)
        self.assertNothingFolds(report)
        self.assertEqual(sorted(part["cage"]["interior_landmarks"] for part in report["parts"]), [0, 1])
        self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)
        # Not exact: the two maps are piecewise linear on different meshes, and
        # where the back's flattening stretches (Linf about 12) one target
        # triangle spans several source ones.
        mean, p99 = round_trip(forward, backward, source_points, target_triangles)
        self.assertLess(mean, 0.005)
        self.assertLess(p99, 0.05)

    def test_heads_of_the_readme_example(self):
        # A lion's head onto a human head, both disks, 5 landmarks. The
        # mannequin's boundary has a sliver ear that the pinned boundary
        # flattens: the transfer lifts it instead of leaving it folded.
        data = os.path.join(BUNDLED_DATA, "heads")
        source = os.path.join(data, "lion-head.off")
        target = os.path.join(data, "mannequin-devil.off")
        landmarks = os.path.join(data, "heads.landmarks.json")
        forward, backward, report = self.map(source, target, landmarks)
        target_points, _ = read_off(target)
        self.assertNothingFolds(report)
        for part in report["parts"]:
            self.assertGreaterEqual(part["boundary_transfer"]["lifted_ears"], 1)
        self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)

    def test_man_against_homer(self):
        # Another body, pose and resolution (17k against 5k vertices): the
        # man's arms hang, with fingers and toes; Homer's forearms point
        # forwards. Two hand-written loops: round the wrists and ankles (with
        # the middle fingertips inside, or not), and through the head,
        # fingertips and toes as FORMATS.md's example. Each leaves
        # protrusions inside a part (hands and feet, or fingers and toes):
        # the automatic slits open those with a landmark at the tip, and the
        # folds that the pinned solve leaves (at the slits' reflex corners,
        # and in the man's fingers without a landmark at the tip, which his
        # flattening shrinks to nothing) are untangled: no part goes onto a
        # common disk. With a landmark at every fingertip (man_homer_hands:
        # Homer has four fingers, so the man's little fingers go to the outer
        # edges of Homer's hands) both hands lie in one part, slit along
        # open paths, whose flattened boundary laps over itself; it is opened
        # (METHOD.md, stage 3) rather than sent onto a common disk, and the
        # part stretches no more than 3 times the part without protrusions.
        source = os.path.join(MESHES, "man.off")
        target = os.path.join(MESHES, "homer.off")
        source_points, _ = read_off(source)
        target_points, target_triangles = read_off(target)
        diagonal = distance(*[[f(p[k] for p in source_points) for k in range(3)] for f in (min, max)])
        for name in ("man_homer", "man_homer_extremities", "man_homer_wrists_fingers",
                     "man_homer_hands"):
            with self.subTest(landmarks=name):
                landmarks = os.path.join(TESTING_DATA, name + ".landmarks.json")
                forward, backward, report = self.map(source, target, landmarks)
                self.assertNothingFolds(report)
                self.assertFalse(any(part["boundary_transfer"]["common_disk"]
                                     for part in report["parts"]))
                if name == "man_homer_hands":
                    stretch = sorted((len(part["landmarks"]), part["source_flattening"]["stretch_l2"],
                                      part["boundary_transfer"]["opened_boundary"])
                                     for part in report["parts"])
                    self.assertLess(stretch[-1][1], 3.0 * stretch[0][1])
                    self.assertEqual([opened for _, _, opened in stretch], [0, 1])
                self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)
                mean, p99 = round_trip(forward, backward, source_points, target_triangles)
                self.assertLess(mean, 0.012 * diagonal)
                self.assertLess(p99, 0.08 * diagonal)

    def test_cow_against_bull_with_the_tail_on_the_path(self):
        # The bundled example: a loop through the four hooves and the tail's
        # tip. The horns stay inside the bull's parts, where the flattening
        # shrinks them to an area scale of 1e-24 and folds; the parts go onto
        # common disks.
        landmarks = os.path.join(BUNDLED_DATA, "cow_bull", "cow_bull.landmarks.json")
        forward, backward, report, cow, bull = self.map_cow_to_bull(landmarks)
        self.assertNothingFolds(report)
        self.assertLandmarksMeet(forward, landmarks, bull[0], 1e-6)
        mean, _ = round_trip(forward, backward, cow[0], bull[1])
        self.assertLess(mean, 0.015)

    def test_meshes_with_holes_map_as_scans_do(self):
        # Two holes punched in each source away from its landmarks: in the
        # bear (one closed path, so every loop is closed) and in the sides of
        # the lion's head (a disk with no path: its rim stays open).
        # The holes are filled for the cut, and the maps are of the holed
        # meshes: their own points, their own triangles, nothing on a patch.
        bears = (os.path.join(MESHES, "bear.off"), os.path.join(MESHES, "bear_bis.off"),
                 os.path.join(TESTING_DATA, "bear_bear_bis.landmarks.json"), (5000, 9000))
        heads = os.path.join(BUNDLED_DATA, "heads")
        lions = (os.path.join(heads, "lion-head.off"), os.path.join(heads, "mannequin-devil.off"),
                 os.path.join(heads, "heads.landmarks.json"), (1000, 8000))
        for source, target, landmarks, centres in (bears, lions):
            with self.subTest(source=os.path.basename(source)):
                holed = os.path.join(self.scratch, "holed_" + os.path.basename(source))
                triangles = punched_copy(source, centres, 0.015, holed)
                with open(landmarks) as f:
                    landmark_vertices = [e["source"]["vertex"] for e in json.load(f)["landmarks"]]
                _, kept = read_off(holed)
                self.assertTrue(all(any(v in t for t in kept) for v in landmark_vertices))
                forward, backward, report = self.map(holed, target, landmarks)
                self.assertEqual(len(report["source"]["filled_hole_edges"]), 2)
                self.assertEqual(report["target"]["filled_hole_edges"], [])
                self.assertNothingFolds(report)
                self.assertEqual(forward.GetNumberOfCells(), triangles)
                cells = backward.GetPointData().GetArray("SourceCellId")
                self.assertLess(cells.GetRange()[1], triangles)
                self.assertGreaterEqual(cells.GetRange()[0], 0)
                target_points, _ = read_off(target)
                self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)

    def test_loose_pieces_without_landmarks_are_left_unmapped(self):
        # A scan's debris: a loose piece that holds no landmark has nothing to
        # map to. It is left out of the cut; its points have no image and no
        # point maps onto it, and the rest maps as without it.
        source = os.path.join(self.scratch, "bear_with_debris.off")
        points, triangles = with_debris(os.path.join(MESHES, "bear.off"), source)
        landmarks = os.path.join(TESTING_DATA, "bear_bear_bis.landmarks.json")
        forward, backward, report = self.map(source, os.path.join(MESHES, "bear_bis.off"), landmarks)
        self.assertNothingFolds(report)
        cells = forward.GetPointData().GetArray("TargetCellId")
        self.assertEqual([cells.GetTuple1(points + i) for i in range(6)], [-1] * 6)
        self.assertGreaterEqual(min(cells.GetTuple1(i) for i in range(points)), 0)
        self.assertEqual(forward.GetNumberOfCells(), triangles + 8)
        self.assertLess(backward.GetPointData().GetArray("SourceCellId").GetRange()[1], triangles)

    def test_flat_triangles_are_mapped_too(self):
        # Three triangles of the bear flattened to zero area: a warning, not
        # an error, and the map is as sound as without them.
        source = os.path.join(self.scratch, "bear_flat.off")
        with_flat_triangles(os.path.join(MESHES, "bear.off"), (1000, 7000, 15000), source)
        landmarks = os.path.join(TESTING_DATA, "bear_bear_bis.landmarks.json")
        target = os.path.join(MESHES, "bear_bis.off")
        forward, backward, report = self.map(source, target, landmarks)
        self.assertNothingFolds(report)
        target_points, target_triangles = read_off(target)
        self.assertLandmarksMeet(forward, landmarks, target_points, 1e-6)
        mean, _ = round_trip(forward, backward, read_off(source)[0], target_triangles)
        self.assertLess(mean, 0.005)

    def test_cow_against_bull_maps_past_the_folds_it_reports(self):
        # The hooves alone on the path and no slits: the tail stays inside a
        # cow part too, shrunk below what double precision keeps, and the
        # cage folds there. The map must still be written, every point on a
        # triangle, the folds reported.
        landmarks = os.path.join(TESTING_DATA, "cow_bull_hooves.landmarks.json")
        forward, backward, report, cow, bull = self.map_cow_to_bull(
            landmarks, "--no-automatic-slits")
        self.assertEqual(report["automatic_open_paths"], [])
        self.assertEqual(forward.GetNumberOfPoints(), len(cow[0]))
        self.assertEqual(backward.GetNumberOfPoints(), len(bull[0]))
        for mapped, prefix, triangles in ((forward, "Target", bull[1]), (backward, "Source", cow[1])):
            cells = mapped.GetPointData().GetArray(prefix + "CellId")
            self.assertTrue(all(0 <= cells.GetTuple1(i) < len(triangles)
                                for i in range(mapped.GetNumberOfPoints())))
        self.assertLandmarksMeet(forward, landmarks, bull[0], 1e-6)
        print("cow/bull: flipped %s" % report["flipped_triangles"])

    def test_cow_against_bull_slits_its_tail_horns_and_ears(self):
        # The hooves on the path, the tail, horns, ears and muzzle inside:
        # the automatic slits open them, from a hoof to the tail and from a
        # hoof to a horn and on from tip to tip, and nothing folds: the folds
        # that the pinned solve leaves at the slits' reflex corners are
        # untangled, and no pair goes onto a common disk. The report lists
        # the slits by name, as open_paths would.
        landmarks = os.path.join(TESTING_DATA, "cow_bull_horns.landmarks.json")
        forward, backward, report, cow, bull = self.map_cow_to_bull(landmarks)
        self.assertNothingFolds(report)
        transfers = [part["boundary_transfer"] for part in report["parts"]]
        self.assertTrue(any(transfer["untangled"] for transfer in transfers))
        self.assertFalse(any(transfer["common_disk"] for transfer in transfers))
        tips = {path[-1] for path in report["automatic_open_paths"]}
        self.assertLessEqual({"tail", "horn_a", "horn_b"}, tips)
        for path in report["automatic_open_paths"]:
            self.assertGreaterEqual(len(path), 2)
        self.assertTrue(report["parameters"]["automatic_slits"])
        self.assertLandmarksMeet(forward, landmarks, bull[0], 1e-6)
        mean, _ = round_trip(forward, backward, cow[0], bull[1])
        self.assertLess(mean, 0.006)

    def test_cow_against_bull_hooves_only_and_sagittally_map_without_folds(self):
        # With no option set: the hooves alone on the path (the tail and
        # muzzle slit automatically), and the sagittal silhouette with the
        # hooves, knees, horns and ears inside both halves (a slit down each
        # leg through its knee, to each horn and on to its ear).
        for name, tips in (("cow_bull_hooves", {"tail"}),
                           ("cow_bull_sagittal", {"front_a", "front_b", "hind_a", "hind_b"})):
            with self.subTest(landmarks=name):
                landmarks = os.path.join(TESTING_DATA, name + ".landmarks.json")
                forward, backward, report, cow, bull = self.map_cow_to_bull(landmarks)
                self.assertNothingFolds(report)
                self.assertLessEqual(tips, {path[-1] for path in report["automatic_open_paths"]})
                self.assertCommonDisksWarned(report)
                if name == "cow_bull_hooves":
                    # The bull's and the cow's horns carry no landmark: the
                    # warning names their tips on both meshes.
                    disk = [line for line in self.warnings.splitlines() if "common disk" in line]
                    self.assertEqual(len(disk), 1, self.warnings)
                    self.assertIn(" source points ", disk[0])
                    self.assertIn("; target points ", disk[0])
                self.assertLandmarksMeet(forward, landmarks, bull[0], 1e-6)
                mean, _ = round_trip(forward, backward, cow[0], bull[1])
                self.assertLess(mean, 0.01)

    def assertCommonDisksWarned(self, report):
        # A pair on the common disk keeps neither part's shape: the user is
        # told which, and what to do about it.
        for part in report["parts"]:
            warned = ("source part %d and target part %d: both went onto a common disk"
                      % (part["source_part"], part["target_part"])) in self.warnings
            self.assertEqual(warned, bool(part["boundary_transfer"]["common_disk"]), self.warnings)

    def map_cow_to_bull(self, landmarks, *options):
        """The bundled cow mapped onto the bull, with both meshes' points and triangles."""
        data = os.path.join(BUNDLED_DATA, "cow_bull")
        source = os.path.join(data, "cow.off")
        target = os.path.join(data, "bull.off")
        return self.map(source, target, landmarks, *options) + (read_off(source), read_off(target))


if __name__ == "__main__":
    unittest.main()
