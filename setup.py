"""Packages the Python API (docs/python.md) for `pip install --no-build-isolation .`.

The package is what the CMake build assembles in <build>/python/instructflow/: __init__.py,
the compiled module _core, its type stubs, py.typed and a copy of instructflow-worker (the
sandbox the model-written programs run in). <build> is $IFL_BUILD_DIR, else ./build when it
holds a built package; otherwise this script configures and builds it with CMake (Release,
no tests) into ./build-python. Nothing is downloaded.
"""

import glob
import os
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = os.path.dirname(os.path.abspath(__file__))
STAGE = os.path.join(ROOT, "build-setuptools", "src", "instructflow")


def built_package(build_dir):
    pkg = os.path.join(build_dir, "python", "instructflow")
    if glob.glob(os.path.join(pkg, "_core*.so")) and os.path.exists(
            os.path.join(pkg, "instructflow-worker")):
        return pkg
    return None


def find_or_build_package():
    env = os.environ.get("IFL_BUILD_DIR")
    if env:
        pkg = built_package(os.path.abspath(env))
        if not pkg:
            sys.exit(f"setup.py: IFL_BUILD_DIR={env} has no built python/instructflow "
                     f"(build the target ifl_python_package there first)")
        return pkg
    pkg = built_package(os.path.join(ROOT, "build"))
    if pkg:
        return pkg
    build_dir = os.path.join(ROOT, "build-python")
    subprocess.check_call([
        "cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
        "-DIFL_BUILD_TESTS=OFF", "-DIFL_BUILD_BENCH=OFF"
    ])
    subprocess.check_call([
        "cmake", "--build", build_dir, "--target", "ifl_python_package", "-j",
        str(os.cpu_count() or 1)
    ])
    return built_package(build_dir)


def stage_package():
    """Copies the built package into build-setuptools/src/instructflow (the package dir)."""
    src = find_or_build_package()
    if os.path.isdir(STAGE):
        shutil.rmtree(STAGE)
    os.makedirs(STAGE)
    for name in os.listdir(src):
        if name == "__pycache__":
            continue
        shutil.copy2(os.path.join(src, name), os.path.join(STAGE, name))


class BuildPy(build_py):
    def run(self):
        stage_package()
        super().run()
        # build_py copies package data without the executable bit on some setuptools versions.
        worker = os.path.join(self.build_lib, "instructflow", "instructflow-worker")
        if os.path.exists(worker):
            os.chmod(worker, 0o755)


class BinaryDistribution(Distribution):
    """A platform wheel: the package holds a compiled module and an executable."""

    def has_ext_modules(self):
        return True


if not os.path.isdir(STAGE):
    os.makedirs(STAGE)  # setuptools checks the package dir before build_py runs

setup(
    cmdclass={"build_py": BuildPy},
    distclass=BinaryDistribution,
    package_data={"instructflow": ["*.so", "*.pyi", "py.typed", "instructflow-worker"]},
    include_package_data=False,
)
