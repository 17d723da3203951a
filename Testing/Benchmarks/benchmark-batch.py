"""densecorr batch's speed-up on MPI: N warped copies of the bundled lion head
(Data/heads) mapped from the lion as template, with 1 and with 2 ranks (and
more if asked), each from scratch; prints the wall time of each, the
speed-up, and what reusing the template saved.

    /usr/bin/python3 Testing/Benchmarks/benchmark-batch.py build/bin/densecorr [N] [RANKS...]

N defaults to 50, RANKS to 1 2. Needs mpirun for more than one rank.

    /usr/bin/python3 Testing/Benchmarks/benchmark-batch.py build/bin/densecorr --simulate [N] [R]

A simulated cluster: one batch of N targets (default 50) on R ranks (default
8, oversubscribing this machine's cores), whose per-target times (batch.csv)
drive a simulation of rank 0's counter handing out targets. The simulation
is first checked against that run's own wall time, then scales the schedule
to 1,000 targets on 64 ranks, with the measured times and with times spread
as a population's are (log-normal, sigma 0.5, for targets of different
sizes), against a static split of the targets in equal blocks."""
import csv
import heapq
import json
import math
import os
import random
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


def dynamic_makespan(seconds, ranks, template_seconds):
    """When the last rank ends, each rank taking the next target as soon as
    it is free (rank 0's counter), and cutting the template once itself."""
    free = [(template_seconds, r) for r in range(ranks)]
    heapq.heapify(free)
    for s in seconds:
        at, rank = heapq.heappop(free)
        heapq.heappush(free, (at + s, rank))
    return max(at for at, _ in free)


def static_makespan(seconds, ranks, template_seconds):
    """The same targets split in equal consecutive blocks, one per rank."""
    size = -(-len(seconds) // ranks)
    return template_seconds + max(sum(seconds[b:b + size]) for b in range(0, len(seconds), size))


def simulate(app, count, ranks):
    scratch = tempfile.mkdtemp()
    try:
        manifest = write_targets(scratch, count)
        output = os.path.join(scratch, "out")
        wall, summary = run_batch(app, manifest, output, ranks)
        with open(os.path.join(output, "batch.csv")) as f:
            rows = [row for row in csv.DictReader(f) if row["status"] == "mapped"]
    finally:
        shutil.rmtree(scratch)
    template = summary["template_seconds"]
    seconds = [float(row["seconds"]) - float(row["template_seconds"]) for row in rows]
    predicted = dynamic_makespan(seconds, ranks, template)
    print("measured: %d targets on %d ranks (%d cores) in %.1f s wall; per target %.2f s mean, "
          "%.2f..%.2f; template %.2f s per rank" % (len(seconds), ranks, os.cpu_count(), wall,
                                                    sum(seconds) / len(seconds), min(seconds),
                                                    max(seconds), template))
    print("the simulation of that run: %.1f s (%.0f%% of the wall time; the rest is the "
          "processes' start, reading the template and the summary)" % (predicted,
                                                                       100 * predicted / wall))
    generator = random.Random(16)
    spreads = {"measured times": lambda: generator.choice(seconds),
               "log-normal spread (sigma 0.5)":
                   lambda: generator.choice(seconds) * generator.lognormvariate(-0.125, 0.5)}
    print("| 1,000 targets | ranks | one rank s | dynamic s | speed-up | efficiency | "
          "static s | efficiency |")
    print("|---|---|---|---|---|---|---|---|")
    for name, draw in spreads.items():
        times = [draw() for _ in range(1000)]
        serial = template + sum(times)
        for r in (1, 8, 64):
            dynamic = dynamic_makespan(times, r, template)
            fixed = static_makespan(times, r, template)
            print("| %s | %d | %.0f | %.1f | %.1f | %.0f%% | %.1f | %.0f%% |" % (
                name, r, serial, dynamic, serial / dynamic, 100 * serial / (r * dynamic),
                fixed, 100 * serial / (r * fixed)))


def main():
    app = os.path.abspath(sys.argv[1])
    if len(sys.argv) > 2 and sys.argv[2] == "--simulate":
        numbers = [int(a) for a in sys.argv[3:]]
        simulate(app, (numbers + [50])[0], (numbers[1:] + [8])[0])
        return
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
