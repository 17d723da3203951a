"""densecorr.read_mesh on hostile files: a RuntimeError that names the file,
said once (no VTK pipeline dump), and the interpreter goes on."""
import os
import struct
import subprocess
import sys
import tempfile
import unittest

HEADER = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
          b"property float y\nproperty float z\nelement face 1\n"
          b"property list uchar int vertex_indices\nend_header\n")
VERTICES = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)

HOSTILE = {
    # These crashed the interpreter (a double free, a SIGSEGV in VTK's reader).
    "truncated.ply": (HEADER + VERTICES[:20], "truncated or damaged"),
    "header_only.ply": (HEADER, "truncated or damaged"),
    "bad_index.ply": (HEADER + VERTICES + struct.pack("<B3i", 3, 0, 1, 7),
                      "face 0 refers to vertex 7 of 3"),
    "nan.off": (b"OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "non-finite coordinate"),
}

SCRIPT = """
import sys, densecorr
for name in sys.argv[1:]:
    try:
        densecorr.read_mesh(name)
        print("read", name)
    except RuntimeError as error:
        print("raised", error)
print("alive")
"""


class ReadMeshTest(unittest.TestCase):
    def test_hostile_files_raise_once_and_the_interpreter_survives(self):
        with tempfile.TemporaryDirectory(dir=os.environ["DENSECORR_TEST_OUTPUT"]) as scratch:
            names = []
            for name, (data, _) in HOSTILE.items():
                names.append(os.path.join(scratch, name))
                with open(names[-1], "wb") as f:
                    f.write(data)
            result = subprocess.run([sys.executable, "-c", SCRIPT, *names],
                                    capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.splitlines()
        self.assertEqual(lines[-1], "alive")
        for line, (name, (_, message)) in zip(lines, HOSTILE.items()):
            self.assertTrue(line.startswith("raised "), line)
            self.assertIn(name, line)
            self.assertIn(message, line)
        self.assertEqual(result.stderr, "")


if __name__ == "__main__":
    unittest.main()
