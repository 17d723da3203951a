"""What `densecorr map` says about the parts: the stage contract carries
lists as lists, so a landmark name with a comma is one name."""
import json
import os

from hostile import ELLIPSOID, SPHERE, SPHERE_LANDMARKS, ScratchTest, run


class ReportTest(ScratchTest):
    def landmarks_with_a_comma(self):
        with open(SPHERE_LANDMARKS) as f:
            landmarks = json.load(f)
        for landmark in landmarks["landmarks"]:
            if landmark["name"] == "north":
                landmark["name"] = "muz,zle"
        path = self.path("comma.landmarks.json")
        with open(path, "w") as f:
            json.dump(landmarks, f)
        return path

    def test_a_landmark_name_with_a_comma_is_one_name_in_report_json(self):
        landmarks = self.landmarks_with_a_comma()
        output = self.path("map")
        result = run("map", SPHERE, ELLIPSOID, "--landmarks", landmarks, "--output", output)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(output, "report.json")) as f:
            report = json.load(f)
        names = [name for part in report["parts"] for name in part["landmarks"]]
        self.assertIn("muz,zle", names)
        self.assertNotIn("muz", names)
        # Each hemisphere: the five landmarks of the path and its pole.
        self.assertEqual([len(part["landmarks"]) for part in report["parts"]], [6, 6])
