"""m.frame(t) against the C++ CPU evaluator (Morph::frame) on one mesh pair of
about 1M vertices, same machine, one run (docs/python.md "Timing").

    PYTHONPATH=build/python /usr/bin/python3 python/bench/time_frame.py \
        build/python/morph_python_frame_timing [REPS]

The pair: a closed capsule of 1,000 rings of 1,000 vertices (1,000,002
vertices, 2,000,000 triangles) and the same capsule bent by 90 degrees
(python/tests/meshes.py), method uniform with 3 candidate planes. Both sides
evaluate t = 0.37 REPS times (default 30) and report the median: into a
buffer they own (C++ frame(t, out); Python frame(t, out=buf)) and into a new
array each call (C++ frame(t) -> std::vector; Python frame(t) -> ndarray).
The C++ program and the Python loops take turns, ROUNDS times (default 3);
each way's time is the least of its rounds' medians, so that a round slowed by
another process on a shared machine does not count.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import meshes  # noqa: E402
import morph  # noqa: E402


def cpp(exe, files, reps):
    out = subprocess.run([exe, *files, "uniform", str(reps)], check=True, capture_output=True, text=True).stdout
    return {line.split()[0]: float(line.split()[1]) for line in out.splitlines()}


def median_ms(call, reps):
    times = []
    for _ in range(reps):
        start = time.perf_counter()
        call()
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times)


def main():
    exe = sys.argv[1]
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    v0, tris = meshes.capsule(rings=1000, sides=1000, length=4.0)
    v1 = meshes.bent(v0)
    with tempfile.TemporaryDirectory() as tmp:
        files = [os.path.join(tmp, n) for n in ("from.f32", "to.f32", "tris.u32")]
        for path, array in zip(files, (v0, v1, tris)):
            np.ascontiguousarray(array).tofile(path)
        start = time.perf_counter()
        m = morph.Morph(v0, v1, tris, method="uniform", planes=3)
        preprocess_s = time.perf_counter() - start
        buf = np.empty((m.vertex_count, 3), np.float32)
        m.frame(0.37)  # first touches
        runs = {"c_into": [], "c_new": [], "py_out": [], "py_new": []}
        for _ in range(rounds):
            c = cpp(exe, files, reps)
            runs["c_into"].append(c["frame_into"])
            runs["c_new"].append(c["frame_new"])
            runs["py_out"].append(median_ms(lambda: m.frame(0.37, out=buf), reps))
            runs["py_new"].append(median_ms(lambda: m.frame(0.37), reps))
    best = {k: min(v) for k, v in runs.items()}
    print(f"{m.vertex_count} vertices, {len(tris)} triangles, uniform, 3 planes; Python preprocessing "
          f"{preprocess_s:.2f} s; {rounds} rounds of {reps} frames, medians per round:")
    for key, label in [("c_into", "C++ Morph::frame(t, out)"), ("c_new", "C++ Morph::frame(t), new vector"),
                       ("py_out", "Python m.frame(t, out=buf)"), ("py_new", "Python m.frame(t), new array")]:
        print(f"  {label:34s} best {best[key]:7.3f} ms   rounds " + " ".join(f"{x:.3f}" for x in runs[key]))
    print(f"ratio Python / C++: into a buffer {best['py_out'] / best['c_into']:.3f}, "
          f"new array {best['py_new'] / best['c_new']:.3f}, "
          f"new array against C++ into a buffer {best['py_new'] / best['c_into']:.3f}")


if __name__ == "__main__":
    main()
