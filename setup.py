"""`pip install --no-build-isolation .`: the extension built by the project's
CMake (python/CMakeLists.txt) with the interpreter pip runs under, the package
python/bouncekit beside it (docs/python.md)."""

import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SRC = pathlib.Path(__file__).parent.resolve()
VERSION = re.search(r"project\(bouncekit VERSION ([0-9.]+)", (SRC / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        subprocess.run(["cmake", "-S", str(SRC), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython_EXECUTABLE={sys.executable}", "-DBUILD_TESTING=OFF", "-DBOUNCEKIT_BENCH=OFF"],
                       check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "bouncekit_python", "-j", "2"], check=True)
        built = sorted((build / "python" / "bouncekit").glob("_bouncekit*.so"))
        if not built:
            raise RuntimeError(f"the CMake build left no _bouncekit*.so in {build / 'python' / 'bouncekit'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


setup(
    version=VERSION,
    packages=["bouncekit"],
    package_dir={"": "python"},
    ext_modules=[Extension("bouncekit._bouncekit", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/pip"}},  # setuptools' own folder inside build/ (ignored by git)
)
