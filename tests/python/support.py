"""Shared by the Python tests: where things are, and the C++ reference (haif_py_reference)."""
import atexit
import hashlib
import json
import os
import shutil
import subprocess
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("HAIF_SOURCE_DIR") or os.path.dirname(os.path.dirname(HERE))


def fixture_dir():
    override = os.environ.get("HAIF_REFERENCE_FIXTURES")
    return override if override else os.path.join(SOURCE_DIR, "..", "shared", "fixtures", "reference_env")


def fixture_names():
    directory = fixture_dir()
    if not os.path.isdir(directory):
        return []
    return sorted(name[:-5] for name in os.listdir(directory) if name.endswith(".json"))


def skip_or_fail(test, message):
    """CI sets CI=true and lays shared/ beside the clone: a missing input is a failure there, a
    visible skip elsewhere."""
    if os.environ.get("CI") == "true":
        test.fail(f"CI=true, so this is a failure: {message}")
    test.skipTest(f"SKIPPED: {message}")


def load_fixture(name):
    with open(os.path.join(fixture_dir(), name + ".json")) as file:
        return json.load(file)


def reference_binary():
    path = os.environ.get("HAIF_PY_REFERENCE")
    if not path or not os.path.isfile(path):
        raise RuntimeError("HAIF_PY_REFERENCE must name the built haif_py_reference (ctest sets it)")
    return path


def reference(*args):
    result = subprocess.run([reference_binary(), *map(str, args)], capture_output=True, check=True)
    return result.stdout


_png_cache = {}


def read_pngs(paths):
    """Decodes PNGs by the C++ side in one call (kept for read_png)."""
    missing = [path for path in paths if path not in _png_cache]
    if missing:
        out = reference("png", *missing)
        for path in missing:
            header, out = out.split(b"\n", 1)
            width, height = map(int, header.split())
            size = width * height * 3
            _png_cache[path] = np.frombuffer(out[:size], dtype=np.uint8).reshape(height, width, 3)
            out = out[size:]
    return [_png_cache[path] for path in paths]


def read_png(path):
    """The RGB pixels of a PNG as a (H, W, 3) uint8 array, decoded by the C++ side."""
    return read_pngs([path])[0]


def sha256(array):
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()


def reference_episode(*args):
    """The C++ episode as one tuple of fields per step (see cpp_reference.cpp)."""
    lines = reference(*args).decode().splitlines()
    return [tuple(line.split()) for line in lines]


def scratch_dir(name):
    """An empty folder private to this test process, removed at exit unless HAIF_KEEP_TEST_SCRATCH
    is set (as the C++ tests' scratch folders)."""
    root = os.environ.get("HAIF_TEST_SCRATCH") or tempfile.gettempdir()
    os.makedirs(root, exist_ok=True)
    path = tempfile.mkdtemp(prefix=f"haif-py-{name}-", dir=root)
    if not os.environ.get("HAIF_KEEP_TEST_SCRATCH"):
        atexit.register(shutil.rmtree, path, True)
    return path
