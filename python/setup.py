# SPDX-License-Identifier: GPL-3.0-or-later
"""Build step of the spall Python package: find libspall-cli (or build it) and copy it
into the package (spall/_lib/), so that the installed package needs no environment
variables. Searched, in order: $SPALL_LIBRARY; pkg-config's libdir of spall (an installed
spall: cmake --install); the source tree's build/ folder; else spall is built here with
CMake into build-python/ (needs the Debian packages of scripts/install-deps.sh)."""
import os
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
LIB = "libspall-cli.so"


def _pkgconfig_libdir():
    if not shutil.which("pkg-config"):
        return None
    r = subprocess.run(["pkg-config", "--variable=libdir", "spall"], capture_output=True, text=True)
    return r.stdout.strip() or None


def find_or_build():
    tried = []
    env = os.environ.get("SPALL_LIBRARY")
    cands = [env] if env else []
    libdir = _pkgconfig_libdir()
    if libdir:
        cands.append(os.path.join(libdir, LIB))
    cands += [os.path.join(SRC, "build", LIB), os.path.join(SRC, "build-python", LIB)]
    for c in cands:
        tried.append(c)
        if os.path.exists(c):
            return os.path.realpath(c)
    if os.path.exists(os.path.join(SRC, "CMakeLists.txt")) and shutil.which("cmake"):
        bdir = os.path.join(SRC, "build-python")
        print(f"spall: {LIB} not found ({', '.join(tried)}); building it with CMake in {bdir}")
        gen = ["-G", "Ninja"] if shutil.which("ninja") else []
        r = subprocess.run(["cmake", "-S", SRC, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release",
                            "-DSPALL_BUILD_TESTS=OFF"] + gen)
        if r.returncode == 0:
            r = subprocess.run(["cmake", "--build", bdir, "--target", "spall_cli", "spall"])
        if r.returncode == 0 and os.path.exists(os.path.join(bdir, LIB)):
            return os.path.realpath(os.path.join(bdir, LIB))
        sys.exit("spall: building libspall-cli failed: CMake said what is missing above (install the "
                 "Debian packages with scripts/install-deps.sh: libfftw3-dev libgsl-dev libmatio-dev "
                 "libhdf5-dev libsndfile1-dev libinih-dev libcjson-dev libplplot-dev ...)")
    sys.exit(f"spall: {LIB} not found (tried {', '.join(tried)}) and no spall source tree with "
             "CMake to build it: install spall (cmake --install) so that pkg-config finds it, or "
             "set SPALL_LIBRARY to the library's path")


class BuildWithLib(build_py):
    def run(self):
        super().run()
        lib = find_or_build()
        dst = os.path.join(self.build_lib, "spall", "_lib")
        os.makedirs(dst, exist_ok=True)
        shutil.copy2(lib, os.path.join(dst, LIB))
        print(f"spall: packaged {lib}")


class BinaryDistribution(Distribution):
    """The package carries a compiled library: a platform wheel, not py3-none-any."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildWithLib}, distclass=BinaryDistribution)
