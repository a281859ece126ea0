"""The package as a user installs it: a venv on Debian's interpreter, `pip install
--no-build-isolation ./tools/python` (setuptools drives the project's CMake; with
HAIF_BUILD_DIR, as ctest sets it, into this build, so nothing is compiled twice), then `import
haif` and one env step from /tmp without PYTHONPATH, haif.__version__ as the package metadata
says, the type files installed, and `pip uninstall haif` leaving no file behind."""
import importlib.util
import os
import subprocess
import sys
import time
import unittest

import support

PACKAGE = os.path.join(support.SOURCE_DIR, "tools", "python")

CHECK = """
import importlib.metadata, os, sys
import haif
assert haif.__file__.startswith(sys.prefix), haif.__file__
env = haif.RoomMazeEnv(rows=2, cols=2, seed=7)
obs, info = env.reset()
obs, reward, terminated, truncated, info = env.step(2)
assert obs.shape == (56, 56, 3) and info["step"] == 1 and info["seed"] == 7
assert haif.__version__ == importlib.metadata.version("haif"), (haif.__version__, importlib.metadata.version("haif"))
here = os.path.dirname(haif.__file__)
assert os.path.isfile(os.path.join(here, "py.typed")) and os.path.isfile(os.path.join(here, "_haif.pyi"))
print(haif.__version__)
"""


def site_files(venv):
    found = []
    for root, _, files in os.walk(os.path.join(venv, "lib")):
        found += [os.path.join(root, f) for f in files if "haif" in os.path.relpath(os.path.join(root, f), venv).lower()]
    return found


class PipInstall(unittest.TestCase):
    def test_install_import_step_uninstall(self):
        for module in ("venv", "ensurepip", "setuptools", "wheel"):
            if importlib.util.find_spec(module) is None:
                support.skip_or_fail(self, f"{module} is missing for {sys.executable} (apt-get install python3-venv python3-setuptools python3-wheel)")
        venv = os.path.join(support.scratch_dir("venv"), "V")
        environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
        if os.environ.get("HAIF_BUILD_DIR"):
            environment["HAIF_CMAKE_BUILD_DIR"] = os.environ["HAIF_BUILD_DIR"]
        environment["HAIF_CMAKE_PARALLEL"] = "2"

        def run(*command, cwd=PACKAGE):
            result = subprocess.run(command, cwd=cwd, env=environment, capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, f"{' '.join(command)}:\n{result.stdout}\n{result.stderr}")
            return result.stdout

        start = time.monotonic()
        run(sys.executable, "-m", "venv", "--system-site-packages", venv)
        pip = os.path.join(venv, "bin", "pip")
        run(pip, "install", "--no-build-isolation", "--no-index", "--disable-pip-version-check", "-q", PACKAGE)
        installed = time.monotonic()
        version = run(os.path.join(venv, "bin", "python"), "-c", CHECK, cwd="/tmp").strip()
        print(f"\nvenv + pip install: {installed - start:.1f} s; haif {version} imported and stepped from /tmp")
        self.assertTrue(site_files(venv))
        run(pip, "uninstall", "-y", "-q", "haif")
        self.assertEqual(site_files(venv), [])
        result = subprocess.run([os.path.join(venv, "bin", "python"), "-c", "import haif"], cwd="/tmp", env=environment,
                                capture_output=True, text=True)
        self.assertIn("No module named 'haif'", result.stderr)


if __name__ == "__main__":
    unittest.main()
