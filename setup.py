"""Build of the optional compiled integrator; everything else is declared in pyproject.toml.

The extension is optional: where it cannot be compiled, the package installs without it and
``underactuated_env.integrator`` runs the same scheme in numpy (to rounding; slower). On x86-64
Linux with glibc it calls glibc's vector math (libmvec) for its sines and cosines.
"""

import ctypes.util
import platform
import sys

from setuptools import Extension, setup

libraries, macros = ["m"], []
if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64") and ctypes.util.find_library("mvec"):
    libraries.append("mvec")
    macros.append(("HAVE_LIBMVEC", "1"))

setup(
    ext_modules=[
        Extension(
            "underactuated_env._integrator",
            sources=["underactuated_env/_integrator.c"],
            depends=["underactuated_env/_integrator_scheme.h"],
            extra_compile_args=["-O3", "-fno-math-errno"] if sys.platform != "win32" else [],
            define_macros=macros,
            libraries=libraries if sys.platform != "win32" else [],
            optional=True,
        )
    ]
)
