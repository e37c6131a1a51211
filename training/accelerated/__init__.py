"""Training under ``jit`` on the JAX functional env (the ``[jax]`` extra): evolution strategies (evosax) and
rejax's PPO and SAC. The policies they write are plain MLPs in ``.npz`` files (:mod:`training.accelerated.mlp`), which
the harness runs with numpy alone."""
