"""Former name of :mod:`training.leaderboard`, kept for one release: ``python -m training.benchmark`` runs it."""

from __future__ import annotations

import warnings

from training.leaderboard import SUITES, Suite, committed_agents, main, policy_name, suite_policies

__all__ = ["SUITES", "Suite", "committed_agents", "main", "policy_name", "suite_policies"]

if __name__ == "__main__":
    warnings.warn("training.benchmark is now training.leaderboard", FutureWarning, stacklevel=1)
    raise SystemExit(main())
