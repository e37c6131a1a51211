"""Build of the optional compiled kernels; everything else is declared in pyproject.toml.

The extension is optional: where it cannot be compiled, the package installs without it and
``underactuated_env.dynamics`` runs its numpy implementation (same results, bit for bit).
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "underactuated_env._kernels",
            sources=["underactuated_env/_kernels.c"],
            # no fused multiply-add and no fast-math: the kernels must round exactly as numpy does
            extra_compile_args=["-O3", "-ffp-contract=off", "-fno-math-errno", "-fopenmp-simd"],
            libraries=["m", "pthread"],
            optional=True,
        )
    ]
)
