"""Landmarks from a file per mesh (3D Slicer markups, .fcsv, CSV): `densecorr
map --source-landmarks A --target-landmarks B` maps as `--landmarks L.json`
with the same landmarks does, and `densecorr landmarks convert` writes that
L.json."""
import itertools
import json
import os

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from hostile import ELLIPSOID, HEADS, SPHERE, SPHERE_LANDMARKS, ScratchTest, run

SCHEMA = ("https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
          "Resources/Schema/markups-schema-v1.0.3.json#")
FCSV_COLUMNS = "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n"


def off_points(path):
    """The vertex positions of an OFF file, as the text gives them."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    count = int(words[1])
    return [tuple(float(w) for w in words[4 + 3 * i:7 + 3 * i]) for i in range(count)]


def in_system(point, system):
    """A mesh (LPS) position as a file in `system` gives it."""
    x, y, z = point
    return (-x, -y, z) if system == "RAS" else (x, y, z)


def text(value):
    """17 significant digits: the double read back is the one written."""
    return "%.17g" % value


def vertex_landmarks(landmark_file, meshes):
    """Per side, (name, position) of each vertex landmark of a densecorr file."""
    with open(landmark_file) as f:
        entries = json.load(f)
    points = [off_points(mesh) for mesh in meshes]
    return [[(e["name"], points[s][e[side]["vertex"]]) for e in entries["landmarks"]]
            for s, side in enumerate(("source", "target"))], entries.get("closed_paths", [])


def control_point(name, position, system):
    return {"id": name, "label": name, "description": "", "associatedNodeID": "",
            "position": list(in_system(position, system)),
            "orientation": [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0],
            "selected": True, "locked": False, "visibility": True, "positionStatus": "defined"}


def write_markups(path, landmarks, system, closed_paths=(), rotate=0):
    """A .mrk.json as 3D Slicer writes it: each path as a closed curve
    (started `rotate` points on), then the points on no path as a point list.
    (json writes the shortest text that reads back as the same double.)"""
    on_paths = {name for path_names in closed_paths for name in path_names}
    where = dict(landmarks)
    markups = []
    for k, names in enumerate(closed_paths):
        names = names[rotate:] + names[:rotate]
        markups.append({"type": "ClosedCurve", "name": "path%d" % k, "coordinateSystem": system,
                        "controlPoints": [control_point(n, where[n], system) for n in names]})
    markups.append({"type": "Fiducial", "name": "F", "coordinateSystem": system,
                    "coordinateUnits": "mm", "locked": False, "labelFormat": "%N-%d",
                    "controlPoints": [control_point(name, p, system)
                                      for name, p in landmarks if name not in on_paths]})
    with open(path, "w") as f:
        json.dump({"@schema": SCHEMA, "markups": markups}, f, indent=4)


def write_fcsv(path, landmarks, system):
    with open(path, "w") as f:
        f.write("# Markups fiducial file version = 4.11\n# CoordinateSystem = %s\n" % system)
        f.write(FCSV_COLUMNS)
        for i, (name, p) in enumerate(landmarks):
            x, y, z = (text(v) for v in in_system(p, system))
            f.write("vtkMRMLMarkupsFiducialNode_%d,%s,%s,%s,0,0,0,1,1,1,0,%s,,\n"
                    % (i, x, y, z, name))


def write_csv(path, landmarks, name_column="name"):
    with open(path, "w") as f:
        f.write("%s,x,y,z\n" % name_column)
        for name, p in landmarks:
            f.write("%s,%s\n" % (name, ",".join(text(v) for v in p)))


def mapped_points(directory):
    """TargetPoint of source_to_target.vtp and SourcePoint of target_to_source.vtp."""
    values = []
    for name, array in (("source_to_target.vtp", "TargetPoint"),
                        ("target_to_source.vtp", "SourcePoint")):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(directory, name))
        reader.Update()
        points = reader.GetOutput().GetPointData().GetArray(array)
        values.append([points.GetComponent(i, k) for i in range(points.GetNumberOfTuples())
                       for k in range(3)])
    return values


class LandmarkFormatsTest(ScratchTest):
    maps = itertools.count()

    def map(self, meshes, *landmark_options):
        output = self.path("map-%d" % next(self.maps))
        result = run("map", *meshes, *landmark_options, "--output", output)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        return output

    def assertMapsAgree(self, output, reference):
        for got, expected in zip(mapped_points(output), mapped_points(reference)):
            self.assertEqual(len(got), len(expected))
            self.assertLessEqual(max(abs(a - b) for a, b in zip(got, expected)), 1e-9, output)

    def assertReportNames(self, output, landmarks):
        with open(os.path.join(output, "report.json")) as f:
            self.assertEqual(json.load(f)["landmarks"], landmarks)

    def test_heads_from_markups_fcsv_and_csv_map_as_from_the_json(self):
        meshes, landmark_file = HEADS[:2], HEADS[2]
        (source, target), _ = vertex_landmarks(landmark_file, meshes)
        reference = self.map(meshes, "--landmarks", landmark_file)
        self.assertReportNames(reference, landmark_file)
        pairs = {
            "markups": ("s.mrk.json", "t.mrk.json",
                        lambda s, t: (write_markups(s, source, "RAS"),
                                      write_markups(t, target, "LPS"))),
            "fcsv": ("s.fcsv", "t.fcsv",
                     lambda s, t: (write_fcsv(s, source, "LPS"), write_fcsv(t, target, "RAS"))),
            "csv": ("s.csv", "t.csv",
                    lambda s, t: (write_csv(s, source), write_csv(t, target[::-1], "label"))),
        }
        for kind, (source_name, target_name, write) in pairs.items():
            with self.subTest(kind):
                source_file, target_file = self.path(source_name), self.path(target_name)
                write(source_file, target_file)
                output = self.map(meshes, "--source-landmarks", source_file,
                                  "--target-landmarks", target_file)
                self.assertMapsAgree(output, reference)
                self.assertReportNames(output, {"source": source_file, "target": target_file})
                self.assertEqual(sorted(os.listdir(output)), [".densecorr", "report.json",
                                 "source_to_target.vtp", "target_to_source.vtp"])

    def test_an_open_curve_is_an_open_path_that_convert_writes(self):
        meshes = [SPHERE, ELLIPSOID]
        (source, target), closed_paths = vertex_landmarks(SPHERE_LANDMARKS, meshes)
        source_file, target_file = self.path("slit.mrk.json"), self.path("no_slit.mrk.json")
        write_markups(source_file, source, "LPS", closed_paths)
        write_markups(target_file, target, "RAS", closed_paths)
        slit = [closed_paths[0][1], "north"]
        with open(source_file) as f:
            document = json.load(f)
        where = dict(source)
        # 3D Slicer's open curve; its first point stands for the closed curve's.
        document["markups"].append({
            "type": "Curve", "name": "slit", "coordinateSystem": "LPS",
            "controlPoints": [control_point(n, where[n], "LPS") for n in slit]})
        for markup in document["markups"]:
            if markup["type"] == "Fiducial":
                markup["controlPoints"] = [p for p in markup["controlPoints"]
                                           if p["label"] != "north"]
        with open(source_file, "w") as f:
            json.dump(document, f)
        converted = self.path("slit.landmarks.json")
        result = run("landmarks", "convert", "--source-landmarks", source_file,
                     "--target-landmarks", target_file, "--output", converted)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(converted) as f:
            written = json.load(f)
        self.assertEqual(written["open_paths"], [slit])
        self.assertEqual(written["closed_paths"], closed_paths)
        # And back to one mesh's markups: the slit a "Curve" again.
        side = self.path("side.mrk.json")
        result = run("landmarks", "convert", "--landmarks", converted, "--side", "source",
                     "--output", side)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(side) as f:
            curves = [m for m in json.load(f)["markups"] if m["type"] == "Curve"]
        self.assertEqual([[p["label"] for p in m["controlPoints"]] for m in curves], [slit])

    def test_a_closed_curve_is_a_closed_path_and_convert_writes_the_json(self):
        meshes = [SPHERE, ELLIPSOID]
        (source, target), closed_paths = vertex_landmarks(SPHERE_LANDMARKS, meshes)
        self.assertEqual(len(closed_paths), 1)
        source_file, target_file = self.path("sphere.mrk.json"), self.path("ellipsoid.mrk.json")
        write_markups(source_file, source, "LPS", closed_paths)
        # The same curve, started at another of its points.
        write_markups(target_file, target, "RAS", closed_paths, rotate=2)
        reference = self.map(meshes, "--landmarks", SPHERE_LANDMARKS)
        output = self.map(meshes, "--source-landmarks", source_file,
                          "--target-landmarks", target_file)
        self.assertMapsAgree(output, reference)

        converted = self.path("converted.landmarks.json")
        result = run("landmarks", "convert", "--source-landmarks", source_file,
                     "--target-landmarks", target_file, "--output", converted)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("7 landmarks, closed paths: 1", result.stdout)
        with open(converted) as f:
            written = json.load(f)
        self.assertEqual(written["closed_paths"], closed_paths)
        self.assertEqual([e["name"] for e in written["landmarks"]], [n for n, _ in source])
        self.assertEqual(set(written["landmarks"][0]["source"]), {"point"})
        self.assertMapsAgree(self.map(meshes, "--landmarks", converted), reference)
        # Converting again replaces the earlier conversion.
        result = run("landmarks", "convert", "--source-landmarks", source_file,
                     "--target-landmarks", target_file, "--output", converted)
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_convert_of_the_heads_maps_as_the_pair_does(self):
        meshes = HEADS[:2]
        (source, target), _ = vertex_landmarks(HEADS[2], meshes)
        source_file, target_file = self.path("s.fcsv"), self.path("t.csv")
        write_fcsv(source_file, source, "RAS")
        write_csv(target_file, target)
        converted = self.path("heads.landmarks.json")
        result = run("landmarks", "convert", "--source-landmarks", source_file,
                     "--target-landmarks", target_file, "--output", converted)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertMapsAgree(self.map(meshes, "--landmarks", converted),
                             self.map(meshes, "--source-landmarks", source_file,
                                      "--target-landmarks", target_file))

    def test_convert_writes_each_side_of_a_json_as_its_meshs_file(self):
        meshes = [SPHERE, ELLIPSOID]
        reference = self.map(meshes, "--landmarks", SPHERE_LANDMARKS)
        (_, target), _ = vertex_landmarks(SPHERE_LANDMARKS, meshes)
        sides = [self.path("sphere.mrk.json"), self.path("ellipsoid.mrk.json")]
        for side, mesh, output in zip(("source", "target"), meshes, sides):
            result = run("landmarks", "convert", "--landmarks", SPHERE_LANDMARKS, "--side", side,
                         "--mesh", mesh, "--output", output)
            self.assertEqual(result.returncode, 0, result.stderr)
        with open(sides[1]) as f:
            curves = [m for m in json.load(f)["markups"] if m["type"] == "ClosedCurve"]
        self.assertEqual(len(curves), 1)
        self.assertEqual(tuple(curves[0]["controlPoints"][0]["position"]), target[0][1])
        self.assertMapsAgree(self.map(meshes, "--source-landmarks", sides[0],
                                      "--target-landmarks", sides[1]), reference)
        # Vertex locations need the mesh; CSV has no room for closed paths,
        # and nothing is written for either.
        csv = self.path("sphere.csv")
        for extra, message in (((), 'landmark "e0": is given as a vertex of the mesh'),
                               (("--mesh", SPHERE), "a CSV file has no closed paths")):
            result = run("landmarks", "convert", "--landmarks", SPHERE_LANDMARKS,
                         "--side", "source", *extra, "--output", csv)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn(message, result.stderr)
            self.assertFalse(os.path.exists(csv))
        result = run("landmarks", "convert", "--landmarks", SPHERE_LANDMARKS, "--mesh", SPHERE,
                     "--output", csv)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--side source|target", result.stderr)

    def pair(self, source_rows, target_rows):
        files = []
        for name, rows in (("s.csv", source_rows), ("t.csv", target_rows)):
            files.append(self.path(name))
            with open(files[-1], "w") as f:
                f.write("name,x,y,z\n" + rows)
        return files

    def test_bad_command_lines_are_usage_errors(self):
        source_file, target_file = self.pair("a,0,0,0\n", "a,0,0,0\n")
        out = self.path("out")
        cases = [
            (["--landmarks", SPHERE_LANDMARKS, "--source-landmarks", source_file,
              "--target-landmarks", target_file], "either as --landmarks L.json or as"),
            (["--source-landmarks", source_file], "--source-landmarks needs --target-landmarks"),
            (["--target-landmarks", target_file], "--target-landmarks needs --source-landmarks"),
            ([], "the landmarks are required: --landmarks L.json, or --source-landmarks A "
                 "--target-landmarks B"),
            (["--source-landmarks", source_file, "--target-landmarks", self.path("t.txt")],
             "--target-landmarks '%s' is not a landmark file densecorr reads: its name must end "
             "in .mrk.json" % self.path("t.txt")),
            (["--source-landmarks", SPHERE_LANDMARKS, "--target-landmarks", target_file],
             "(a densecorr landmark file, for both meshes, goes to --landmarks)"),
            (["--source-landmarks", source_file, "--target-landmarks", target_file,
              "--output", target_file], "--output '%s' is also --target-landmarks" % target_file),
        ]
        for options, message in cases:
            with self.subTest(message):
                output = [] if "--output" in options else ["--output", out]
                result = run("map", SPHERE, ELLIPSOID, *options, *output)
                self.assertFailsCleanly(result, message, "usage: densecorr map", code=2)
                self.assertFalse(os.path.exists(out))
        for args, message in [
                ([], "expected a subcommand: convert"),
                (["list"], "unknown subcommand 'list'"),
                (["convert", "--source-landmarks", source_file, "--target-landmarks", target_file],
                 "option --output is required"),
                (["convert", "--output", self.path("l.json")],
                 "options --source-landmarks and --target-landmarks are required"),
                (["convert", "--landmarks", SPHERE_LANDMARKS, "--source-landmarks", source_file,
                  "--output", self.path("x.csv")],
                 "--landmarks L.json or --source-landmarks/--target-landmarks, not both"),
                (["convert", "--source-landmarks", source_file, "--target-landmarks", target_file,
                  "--side", "source", "--output", self.path("l.json")],
                 "--side and --mesh go with --landmarks L.json"),
                (["convert", "--landmarks", SPHERE_LANDMARKS, "--side", "source",
                  "--output", self.path("l.fcsv")], "written as .mrk.json (3D Slicer markups) or .csv"),
                (["convert", "--source-landmarks", source_file, "--target-landmarks", target_file,
                  "--output", source_file], "--output '%s' is also --source-landmarks"
                 % source_file)]:
            with self.subTest(message):
                result = run("landmarks", *args)
                self.assertFailsCleanly(result, message, "usage: densecorr landmarks", code=2)
        result = run("help")
        self.assertIn("landmarks\tconvert a landmark file per mesh", result.stdout)

    def test_bad_landmarks_name_the_file_and_nothing_is_written(self):
        out = self.path("out")
        cases = [
            (("a,0,0,0\nb,1,0,0\n", "a,0,0,0\n"),
             "t.csv (target): has no landmark \"b\" of %s (source)" % self.path("s.csv")),
            (("a,0,0,0\n", "a,0,0,0\nc,1,0,0\n"),
             "s.csv (source): has no landmark \"c\" of %s (target)" % self.path("t.csv")),
            (("a,0,nan,0\n", "a,0,0,0\n"),
             "s.csv: line 2 (\"a\"): y is \"nan\": coordinates must be finite"),
            (("a,0,0\n", "a,0,0,0\n"), "s.csv: line 2: has 3 columns, the header (line 1) has 4"),
            (("a,0,0,0\na,1,1,1\n", "a,0,0,0\n"),
             "s.csv: line 3 (\"a\"): the label \"a\" is repeated"),
            # Far off the mesh: the resolution's message names both files.
            (("a,1e6,0,0\n", "a,0,0,0\n"), "%s and %s: landmark \"a\" (source): point "
             "(1000000, 0, 0) lies at least" % (self.path("s.csv"), self.path("t.csv"))),
        ]
        for rows, message in cases:
            with self.subTest(message):
                source_file, target_file = self.pair(*rows)
                result = run("map", SPHERE, ELLIPSOID, "--source-landmarks", source_file,
                             "--target-landmarks", target_file, "--output", out)
                self.assertFailsCleanly(result, message)
                self.assertNotIn(".landmarks.json", result.stderr)
                self.assertFalse(os.path.exists(out))
                converted = self.path("l.json")
                result = run("landmarks", "convert", "--source-landmarks", source_file,
                             "--target-landmarks", target_file, "--output", converted)
                if "lies at least" in message:
                    # Only a mesh tells a point too far off: the conversion is fine.
                    self.assertEqual(result.returncode, 0, result.stderr)
                    os.remove(converted)
                else:
                    self.assertFailsCleanly(result, message)
                    self.assertFalse(os.path.exists(converted))

    def test_convert_never_replaces_a_file_of_the_users(self):
        source_file, target_file = self.pair("a,0,0,0\n", "a,1,1,1\n")
        notes = self.path("notes.json")
        with open(notes, "w") as f:
            f.write('{"my": "notes"}')
        result = run("landmarks", "convert", "--source-landmarks", source_file,
                     "--target-landmarks", target_file, "--output", notes)
        self.assertFailsCleanly(result, "notes.json: exists and is not a densecorr landmark file; "
                                "nothing was done")
        with open(notes) as f:
            self.assertEqual(f.read(), '{"my": "notes"}')
