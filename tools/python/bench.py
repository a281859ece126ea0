#!/usr/bin/env python3
"""Steps per second of haif's environment from Python, side by side in one run: one env, the
vector env (n = 16, 64 with 1 and 2 threads) and Farama MiniGrid where it is importable.

    /usr/bin/python3 tools/python/bench.py [--seconds 2] [--rooms 3x3]   (finds build/python itself)

Every figure is RGB 56x56 observations under a forward-biased random walk (60 % forward), auto-
resetting at the end of an episode. The load average is printed first: on a shared machine, rerun
when it is low."""
import argparse
import os
import sys
import threading
import time

import numpy as np

try:
    import haif
except ImportError:
    # Without PYTHONPATH: the package that tools/setup.sh builds into <repo>/build/python.
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "python"))
    try:
        import haif
    except ImportError as error:
        sys.exit(f"bench: cannot import haif ({error}): build it (tools/setup.sh) or set PYTHONPATH (docs/PYTHON.md)")


def cpp_two_threads(rows, cols, seconds):
    """Two C++ envs on two threads at once (the GIL is released): what the machine gives two
    threads right now, the ceiling of the 2-thread vector figures."""
    rates = []
    threads = [threading.Thread(target=lambda: rates.append(haif._haif._cpp_steps_per_second(rows, cols, seconds)))
               for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return sum(rates)


def one_env(rows, cols, seconds, copy):
    env = haif.RoomMazeEnv(rows=rows, cols=cols, seed=0, copy=copy)
    env.reset()
    actions = np.random.default_rng(0).choice(3, size=100_000, p=[0.2, 0.2, 0.6]).tolist()
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for a in actions:
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()
        steps += len(actions)
    return steps / (time.perf_counter() - start)


def vector_env(rows, cols, seconds, n, threads):
    env = haif.VectorEnv(n, rows=rows, cols=cols, seed=0, num_threads=threads)
    env.reset()
    actions = np.random.default_rng(0).choice(3, size=(1024, n), p=[0.2, 0.2, 0.6]).astype(np.int64)
    for row in actions[:64]:  # let the pool's threads start
        env.step(row)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for row in actions:
            env.step(row)
        steps += actions.size
    return steps / (time.perf_counter() - start)


def minigrid(seconds):
    try:
        import gymnasium
        import minigrid  # noqa: F401  (registers the MiniGrid envs)
        from minigrid.wrappers import RGBImgPartialObsWrapper
    except ImportError:
        return None
    env = RGBImgPartialObsWrapper(gymnasium.make("MiniGrid-MultiRoom-N4-S5-v0"), tile_size=8)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        _, _, terminated, truncated, _ = env.step(int(rng.choice(3, p=[0.2, 0.2, 0.6])))
        steps += 1
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="per measurement (default 2)")
    parser.add_argument("--rooms", default="3x3", help="room layout ROWSxCOLS (default 3x3, rooms of 4 tiles)")
    args = parser.parse_args()
    rows, cols = (int(v) for v in args.rooms.split("x"))
    load = os.getloadavg()
    print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} CPUs; python {sys.version.split()[0]}, "
          f"numpy {np.__version__}; {args.rooms} mazes of 4-tile rooms, RGB 56x56")
    rows_out = [("C++ alone, one env, one thread (the ceiling)", haif._haif._cpp_steps_per_second(rows, cols, args.seconds)),
                ("C++ alone, two envs on two threads, total", cpp_two_threads(rows, cols, args.seconds)),
                ("one env (copy=True: a new array per step)", one_env(rows, cols, args.seconds, True)),
                ("one env (copy=False: read-only views)", one_env(rows, cols, args.seconds, False))]
    for n in (16, 64):
        for threads in (1, 2):
            rows_out.append((f"vector env n={n}, {threads} thread{'s' if threads > 1 else ''}",
                             vector_env(rows, cols, args.seconds, n, threads)))
    farama = minigrid(args.seconds)
    rows_out.append(("Farama MiniGrid (MultiRoom, RGB partial obs)", farama))
    width = max(len(name) for name, _ in rows_out)
    for name, rate in rows_out:
        shown = "not importable here" if rate is None else f"{rate:>12,.0f} steps/s"
        print(f"  {name:<{width}}  {shown}")


if __name__ == "__main__":
    main()
