#!/usr/bin/python3
"""Compares two `haif eval` output folders for a change that must not change behaviour.

Every episode record must match field for field, except the agent's identity (its key and
resolved options, which change with any config key's name) and the decision times (wall clock);
every recorded steps file must match byte for byte. Prints one line per difference and a
summary line; exit 1 when anything differs.

Usage: tools/compare_eval_dirs.py OLD_DIR NEW_DIR
"""
import json
import os
import sys

IGNORED = {"agent", "agent_options", "key", "decision_ms_median", "decision_ms_p95"}


def episodes(folder):
    out = {}
    with open(os.path.join(folder, "episodes.jsonl")) as f:
        for line in f:
            record = json.loads(line)
            out[(record["suite"], record["config"], record["seed"])] = {k: v for k, v in record.items() if k not in IGNORED}
    return out


def steps_files(folder):
    root = os.path.join(folder, "steps")
    out = {}
    if not os.path.isdir(root):
        return out
    for agent in os.listdir(root):  # one folder per agent identity; the identity is ignored
        for base, _, files in os.walk(os.path.join(root, agent)):
            for name in files:
                path = os.path.join(base, name)
                out[os.path.relpath(path, os.path.join(root, agent))] = path
    return out


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    old_dir, new_dir = sys.argv[1:]
    differences = 0
    old, new = episodes(old_dir), episodes(new_dir)
    for key in sorted(set(old) | set(new)):
        if old.get(key) != new.get(key):
            differences += 1
            print("DIFF episode", *key)
    old_steps, new_steps = steps_files(old_dir), steps_files(new_dir)
    for name in sorted(set(old_steps) | set(new_steps)):
        a, b = old_steps.get(name), new_steps.get(name)
        if a is None or b is None or open(a, "rb").read() != open(b, "rb").read():
            differences += 1
            print("DIFF steps", name)
    print(f"{len(old)} and {len(new)} episodes, {len(old_steps)} and {len(new_steps)} steps files: "
          f"{'identical' if differences == 0 else str(differences) + ' differ'}")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
