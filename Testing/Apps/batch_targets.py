"""The targets of the batch tests: a template (the sphere) and targets made
from it by known warps, each at its own pose, in a manifest; one target's
landmarks lack "south", so that it fails. Shared by the command's tests
(test_batch.py) and the Python API's (Testing/Python/test_batch.py)."""
import json
import math

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from hostile import SPHERE, SPHERE_LANDMARKS, ScratchTest
from test_landmark_formats import off_points

AMPLITUDES = [-0.3, -0.15, 0.1, 0.2, 0.35]


def warped(point, amplitude):
    """The generating warp: stretched along z, thinned across."""
    x, y, z = point
    return (x * (1 - amplitude / 2), y * (1 - amplitude / 2), z * (1 + amplitude))


def posed(point, angle, shift):
    """A rotation about z and a shift: each target at a pose of its own."""
    x, y, z = point
    c, s = math.cos(angle), math.sin(angle)
    return (c * x - s * y + shift, s * x + c * y, z - shift)


def read_points(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    return mesh, [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]


def mapped_images(path):
    mesh, _ = read_points(path)
    images = mesh.GetPointData().GetArray("TargetPoint")
    return [images.GetTuple3(i) for i in range(images.GetNumberOfTuples())]


def cosine(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    return dot / math.sqrt(sum(x * x for x in a) * sum(y * y for y in b))


class BatchTargets(ScratchTest):
    def setUp(self):
        super().setUp()
        self.template_landmarks = self.path("template.landmarks.json")
        with open(SPHERE_LANDMARKS) as f:
            landmarks = json.load(f)
        # The sphere's loop and poles, and every 7th vertex as an interior
        # landmark: a warp that changes areas by a third leaves the map
        # within a few percent of the truth only where it is pinned often.
        used = {e["source"]["vertex"] for e in landmarks["landmarks"]}
        landmarks["landmarks"] += [{"name": "v%d" % v, "source": {"vertex": v},
                                    "target": {"vertex": v}}
                                   for v in range(0, 162, 7) if v not in used]
        with open(self.template_landmarks, "w") as f:
            json.dump(landmarks, f)
        with open(SPHERE) as f:
            header, counts, *rest = [line for line in f if line.strip()]
        self.vertex_count = int(counts.split()[0])
        faces = rest[self.vertex_count:]
        self.truth = {}
        rows = []
        for k, amplitude in enumerate(AMPLITUDES):
            name = "t%d" % k
            points = [posed(warped(p, amplitude), 0.4 * k, 0.1 * k) for p in off_points(SPHERE)]
            self.truth[name] = points
            with open(self.path(name + ".off"), "w") as f:
                f.write("OFF\n%s" % counts)
                f.writelines("%.17g %.17g %.17g\n" % p for p in points)
                f.writelines(faces)
            rows.append((name + ".off", self.target_landmarks(name, k, points), name))
        self.manifest = self.path("targets.csv")
        with open(self.manifest, "w") as f:
            f.write("mesh,landmarks,id\n")
            f.writelines("%s,%s,%s\n" % row for row in rows)

    def target_landmarks(self, name, k, points):
        """The sphere's landmark file (the same vertices on every target) for
        most; a CSV of the positions for one; one without "south" fails."""
        with open(self.template_landmarks) as f:
            landmarks = json.load(f)
        if k == 2:
            with open(self.path(name + ".csv"), "w") as f:
                f.write("name,x,y,z\n")
                f.writelines("%s,%.17g,%.17g,%.17g\n" % ((e["name"],) + points[e["target"]["vertex"]])
                             for e in landmarks["landmarks"])
            return name + ".csv"
        if k == 3:
            landmarks["landmarks"] = [e for e in landmarks["landmarks"] if e["name"] != "south"]
        with open(self.path(name + ".landmarks.json"), "w") as f:
            json.dump(landmarks, f)
        return name + ".landmarks.json"
