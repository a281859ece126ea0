"""Builds haif's compiled module (_haif) with the project's CMake, as pybind11's CMake example
does, so that `pip install ./tools/python` gives the same module as `cmake --build build`.

The extension needs the C++ libraries of the whole source tree (core, env), so this folder is
built in place, inside its repository. Environment variables:
  HAIF_CMAKE_BUILD_DIR  an existing CMake build folder of this source tree to build the module in
                        (`build/` after tools/setup.sh: then the install compiles nothing new);
                        by default a private, LibTorch-free configuration under build/ here.
  HAIF_CMAKE_PARALLEL   compile jobs (default: the CPU count).
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))


def project_version():
    with open(os.path.join(SOURCE_DIR, "CMakeLists.txt")) as file:
        match = re.search(r"project\(haif VERSION ([0-9.]+)", file.read())
    if not match:
        sys.exit(f"haif setup: error: no `project(haif VERSION ...)` in {SOURCE_DIR}/CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("HAIF_CMAKE_BUILD_DIR") or os.path.join(os.path.abspath(self.build_temp), "cmake")
        if not os.path.isfile(os.path.join(build_dir, "CMakeCache.txt")):
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", SOURCE_DIR, "-B", build_dir, *generator, "-DCMAKE_BUILD_TYPE=Release",
                            "-DHAIF_WITH_TORCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("HAIF_CMAKE_PARALLEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", build_dir, "--target", "haif_python", "--parallel", jobs], check=True)
        built = os.path.join(build_dir, "python", "haif", os.path.basename(self.get_ext_filename(ext.name)))
        if not os.path.isfile(built):
            sys.exit(f"haif setup: error: CMake built no {built} (is pybind11-dev installed? see docs/PYTHON.md)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(version=project_version(), ext_modules=[Extension("haif._haif", sources=[])], cmdclass={"build_ext": CMakeBuild})
