"""The benchmark around the env: the harness, RL training, imitation and the cycle clone, in floors.

* :mod:`training.common`: flag checks and ``key=value`` parsing, the Dask fan-out, progress bars.
* :mod:`training.harness`: suites and their sampler, scoring (the tolerance ladder, intervals), the policy
  registry, and the commands ``evaluate``, ``leaderboard``, ``robustness``, ``stress``, ``min_time``,
  ``reproducibility``.
* :mod:`training.rl`: SB3 and sb3-contrib training (``train``, ``tune``), its envs, curricula and residual RL.
* :mod:`training.imitation.bc`: demonstrations as Minari datasets (``collect``), behaviour cloning and DAgger (``bc``).
* :mod:`training.cycle_clone`: the structured learned policy (a network inside hand-written segments).
* :mod:`training.accelerated`: training under ``jit`` on the JAX functional env (evosax's ES, rejax's PPO and SAC).

A floor imports only the floors below it; the harness imports no method and builds every policy through
:func:`training.harness.registry.make_policy`. The project's policies are registered here, by name, with
the string of their loader (nothing is imported until a spec asks for it).
"""

from training.harness.registry import register

_BASELINES = "training.harness.baselines"
_SB3 = "training.rl.sb3_policies"

register("reference", f"{_BASELINES}:reference", "model-based", "the three-phase controller (improved design)")
register("paper", f"{_BASELINES}:paper", "model-based", "the three-phase controller, the paper's design")
register("optimal", f"{_BASELINES}:optimal", "model-based", "minimum-time maneuvers tracked by TVLQR (CasADi)")
register("arcs", f"{_BASELINES}:arcs", "model-based", "short bang-bang maneuvers by batched shooting")
register("mpc", f"{_BASELINES}:mpc", "model-based", "bang-bang maneuvers re-fitted every period (compiled)")
register("zero", f"{_BASELINES}:zero", "baseline", "u = 0")
register("random", f"{_BASELINES}:random", "baseline", "uniform actions")
register("pd", f"{_BASELINES}:pd", "baseline", "a PD law on the base alone (first-order control, no steering)")
register(
    "layered:",
    f"{_BASELINES}:layered",
    "end-to-end",
    "another policy behind the delay predictor and the Kalman filter the env declares (layered:ppo:PATH)",
    kind_entry_point=f"{_BASELINES}:layered_kind",
)
for _algo in ("ppo", "sac", "td3", "a2c", "ddpg", "tqc", "crossq", "recurrentppo"):
    register(
        f"{_algo}:",
        f"{_SB3}:load_{_algo}",
        "end-to-end",
        f"a saved {_algo.upper()} model",
        kind_entry_point=f"{_SB3}:run_kind",
    )
register(
    "cycleclone:",
    "training.cycle_clone.policy:load",
    "structured",
    "a network naming each coast, cycle or push, inside hand-written segments",
)
register(
    "es:",
    "training.accelerated.mlp:load",
    "end-to-end",
    "an MLP trained by evolution strategies under jit (training.accelerated.es)",
)
for _algo in ("ppo", "sac"):
    register(
        f"jax{_algo}:",
        "training.accelerated.mlp:load",
        "end-to-end",
        f"an MLP trained by rejax's {_algo.upper()} under jit (training.accelerated.agents)",
    )
register(
    "cycleexpert:",
    "training.cycle_clone.expert:expert_policy",
    "model-based",
    "the cycle clone's expert (paper, simulated or model; +memory, +brake)",
)
