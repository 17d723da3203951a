"""densecorr batch's speed-up on MPI: N warped copies of the bundled lion head
(Data/heads) mapped from the lion as template, with 1 and with 2 ranks (and
more if asked), each from scratch; prints the wall time of each, the
speed-up, and what reusing the template saved.

    /usr/bin/python3 Testing/Benchmarks/benchmark-batch.py build/bin/densecorr [N] [RANKS...]

N defaults to 50, RANKS to 1 2. Needs mpirun for more than one rank."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADS = os.path.join(ROOT, "Data", "heads")


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    vertices, faces = int(words[1]), int(words[2])
    points = [tuple(float(w) for w in words[4 + 3 * i:7 + 3 * i]) for i in range(vertices)]
    rest = words[4 + 3 * vertices:]
    return points, [rest[4 * f:4 * f + 4] for f in range(faces)]


def warped(point, k):
    """Target k's smooth warp: a stretch and a gentle bend, amplitude by k."""
    a = 0.15 * math.sin(1.7 * k)
    b = 0.1 * math.cos(2.3 * k)
    x, y, z = point
    return (x * (1 + a), y * (1 - a / 2) + b * x * x, z * (1 + b))


def write_targets(directory, count):
    points, faces = read_off(os.path.join(HEADS, "lion-head.off"))
    with open(os.path.join(HEADS, "heads.landmarks.json")) as f:
        landmarks = json.load(f)
    for entry in landmarks["landmarks"]:
        entry["target"] = dict(entry["source"])  # the lion's own vertices
    target_landmarks = os.path.join(directory, "lion.landmarks.json")
    with open(target_landmarks, "w") as f:
        json.dump(landmarks, f)
    with open(os.path.join(directory, "targets.csv"), "w") as manifest:
        manifest.write("mesh,landmarks,id\n")
        for k in range(count):
            name = "lion_%03d.off" % k
            with open(os.path.join(directory, name), "w") as f:
                f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
                f.writelines("%.9g %.9g %.9g\n" % warped(p, k) for p in points)
                f.writelines(" ".join(face) + "\n" for face in faces)
            manifest.write("%s,lion.landmarks.json,lion_%03d\n" % (name, k))
    return os.path.join(directory, "targets.csv")


def run_batch(app, manifest, output, ranks):
    command = [app, "batch", os.path.join(HEADS, "lion-head.off"), "--landmarks",
               os.path.join(HEADS, "heads.landmarks.json"), "--targets", manifest,
               "--output", output]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
    start = time.time()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    seconds = time.time() - start
    with open(os.path.join(output, "batch_summary.json")) as f:
        return seconds, json.load(f)


def main():
    app = os.path.abspath(sys.argv[1])
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 50
    all_ranks = [int(r) for r in sys.argv[3:]] or [1, 2]
    scratch = tempfile.mkdtemp()
    try:
        manifest = write_targets(scratch, count)
        base = None
        print("| ranks | targets | wall s | speed-up | mapped | template s | reused by | saved s |")
        print("|---|---|---|---|---|---|---|---|")
        for ranks in all_ranks:
            output = os.path.join(scratch, "out_%d" % ranks)
            seconds, summary = run_batch(app, manifest, output, ranks)
            base = base or seconds
            print("| %d | %d | %.1f | %.2f | %d | %.3f | %d | %.2f |" % (
                ranks, count, seconds, base / seconds, summary["mapped"],
                summary["template_seconds"], summary["template_reused_by"],
                summary["saved_seconds"]))
    finally:
        shutil.rmtree(scratch)


main()
