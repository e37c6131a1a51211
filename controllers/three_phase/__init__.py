"""The paper's three-phase steering controller as a stable-baselines3-style policy.

De Luca, Mattone and Oriolo (1996), Sects. 2.3 and 4.2. At every decision point the
controller reads the state from the observation (:func:`underactuated_env.obs_to_state`)
and plans one open-loop segment, which it then plays out step by step (sampled feedback
across segments, open loop within one):

1. **alignment** (Sect. 2.3, phase 1): bring ``q1`` to its goal at rest
   (:mod:`controllers.alignment`).
2. **transition** (Sect. 4.2): coasting (``u = 0`` keeps ``dq2`` constant) and
   velocity-shaping cycles until the contraction conditions hold.
3. **contraction** (Sect. 4.2): iterative steering with the cyclic input of Fig. 2, its
   duration ``T2`` from eq. (7) and its amplitude ``A`` from eq. (9), so that
   ``|e2'| <= eta1 |e2|`` (10) and ``|dq2'| <= eta2 |dq2|`` (11). ``q1`` returns to its
   goal at the end of every cycle.

Contraction conditions for every quadrant (generalizing eq. 12): eq. (9) says one cycle at
``q2`` changes ``dq2`` only with the sign of ``sin 2 q2``. To brake, ``dq2`` must have the
opposite sign; to approach the goal, ``dq2`` must point at it. So with
``sigma = sign(sin 2 q2_goal)`` the goal must be approached from the side ``sigma`` (from
above in Q1/Q3, from below in Q2/Q4), through the part of the goal's quadrant on that side,
with ``sign(dq2) = -sigma``. For a goal on a singular line ``q2 = k pi/2`` either side will
do; the controller takes the side its velocity already points from.

Two planners choose ``A`` (and ``T2``) for each cycle (:mod:`.planners`):

* ``"nilpotent"``: eqs. (7) and (9) in closed form, as in the paper;
* ``"model"``: the same targets met on the true reduced model, by simulating candidate
  cycles in one batch of the integrator and taking the best (:mod:`.search`).

The package: :mod:`.config` (tuning), :mod:`.geometry` (quadrants, singular lines),
:mod:`.cycles` (cycle inputs and their simulation), :mod:`.search` (candidate cycles, typed
costs), :mod:`.planners`, the phases (:mod:`.transition`, :mod:`.contraction`,
:mod:`.steering`) and :mod:`.policy` (SB3's ``predict``, single and batched).
"""

from controllers.three_phase.config import PAPER_CONFIG, ControllerConfig
from controllers.three_phase.policy import PhaseRecord, ThreePhaseController

__all__ = ["PAPER_CONFIG", "ControllerConfig", "PhaseRecord", "ThreePhaseController"]
