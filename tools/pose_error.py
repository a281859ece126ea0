#!/usr/bin/python3
"""The haif agent's pose error under odometry drift, from the steps a `haif eval --steps N` wrote.

Per step, the pose the agent believed when it decided (its map frame: the episode's start, x along
the start heading, y to its right) against the true pose it decided from, in that frame; and, for
comparison, the odometry it was told. Writes a CSV of the mean errors per step (over the
episodes still running) and, with --plot, a PNG drawn by gnuplot.

Usage: tools/pose_error.py --label NAME=STEPS_DIR [--label ...] --csv OUT.csv [--plot OUT.png]
STEPS_DIR is a folder of step files (searched recursively for *.jsonl), e.g.
RESULTS/steps/haif@VARIANT/exploration. Each label is one line of the figure; the CSV and the
printed summary also give the error of the odometry the agent was told, in the same episodes.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

DIRECTIONS = [(1, 0), (0, 1), (-1, 0), (0, -1)]  # east, south, west, north (env::direction_vector)
MIN_EPISODES = 10


def in_start_frame(start, pose):
    forward = DIRECTIONS[start[2] % 4]
    right = DIRECTIONS[(start[2] + 1) % 4]
    dx, dy = pose[0] - start[0], pose[1] - start[1]
    return (dx * forward[0] + dy * forward[1], dx * right[0] + dy * right[1], (pose[2] - start[2]) % 4)


def errors_of(path):
    """Per decision: (position error of the belief, of the odometry; heading wrong 0/1 for each)."""
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    if not lines or lines[0].get("phase") != "start":
        raise SystemExit(f"{path}: not a steps file of haif eval --steps (no start line)")
    start = (lines[0]["x"], lines[0]["y"], lines[0]["dir"])
    out = []
    for before, line in zip(lines, lines[1:]):
        believed = line.get("diagnostics", {}).get("believed")
        if believed is None or line.get("phase") != "explore":
            continue
        truth = in_start_frame(start, (before["x"], before["y"], before["dir"]))
        told = before.get("odometry")
        position = abs(believed["x"] - truth[0]) + abs(believed["y"] - truth[1])
        heading = int(believed["dir"] % 4 != truth[2])
        odometry = (abs(told[0] - truth[0]) + abs(told[1] - truth[1]), int(told[2] % 4 != truth[2])) if told else (None, None)
        out.append((position, heading) + odometry)
    return out


def mean_curves(folder):
    files = sorted(glob.glob(os.path.join(folder, "**", "*.jsonl"), recursive=True))
    if not files:
        raise SystemExit(f"{folder}: no step files")
    per_episode = [errors_of(f) for f in files]
    longest = max(len(e) for e in per_episode)
    curves = []
    for t in range(longest):
        rows = [e[t] for e in per_episode if t < len(e)]
        mean = lambda k: sum(r[k] for r in rows if r[k] is not None) / max(1, sum(r[k] is not None for r in rows))
        curves.append((t + 1, len(rows), mean(0), mean(1), mean(2), mean(3)))
    overall = [sum(r[k] for e in per_episode for r in e if r[k] is not None) / max(1, sum(len(e) for e in per_episode)) for k in range(4)]
    return curves, len(files), overall


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--label", action="append", required=True, help="NAME=STEPS_DIR")
    parser.add_argument("--csv", required=True)
    parser.add_argument("--plot")
    args = parser.parse_args()
    labelled = []
    for item in args.label:
        if "=" not in item:
            raise SystemExit(f"--label {item}: expected NAME=STEPS_DIR")
        name, folder = item.split("=", 1)
        labelled.append((name, mean_curves(folder)))
    rows = ["label,step,episodes,position_error,heading_wrong,odometry_position_error,odometry_heading_wrong"]
    for name, (curves, _, _) in labelled:
        rows += [f"{name},{t},{n},{p:.4f},{h:.4f},{op:.4f},{oh:.4f}" for t, n, p, h, op, oh in curves]
    tmp = args.csv + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(rows) + "\n")
    os.replace(tmp, args.csv)
    for name, (_, episodes, overall) in labelled:
        print(f"{name}: {episodes} episodes, mean position error {overall[0]:.3f} cells (odometry {overall[2]:.3f}), "
              f"heading wrong {100 * overall[1]:.1f} % of steps (odometry {100 * overall[3]:.1f} %)")
    if args.plot:
        with tempfile.TemporaryDirectory() as tmpdir:
            plots = []
            for k, (name, (curves, _, _)) in enumerate(labelled):
                data = os.path.join(tmpdir, f"{k}.dat")
                # A mean over fewer than MIN_EPISODES episodes still running is one episode's noise.
                with open(data, "w") as f:
                    f.write("".join(f"{t} {p}\n" for t, n, p, _, _, _ in curves if n >= MIN_EPISODES))
                plots.append(f"'{data}' using 1:2 with lines lw 2 title \"{name}\"")
            script = (f"set terminal pngcairo size 800,450 noenhanced\nset output '{args.plot}.tmp'\nset xlabel 'step'\n"
                      f"set ylabel 'believed pose: position error (cells)'\nset title 'mean over the episodes still running (at least {MIN_EPISODES})'\n"
                      "set grid\nset key top left\nplot " + ", ".join(plots) + "\n")
            subprocess.run(["gnuplot"], input=script.encode(), check=True)
            os.replace(args.plot + ".tmp", args.plot)


if __name__ == "__main__":
    sys.exit(main())
