"""The observation encoding, now in :mod:`underactuated_env.task` (this name is kept for one release)."""

from underactuated_env.task import OBS_DIM, encode_one, obs_to_state, state_to_obs

__all__ = ["OBS_DIM", "encode_one", "obs_to_state", "state_to_obs"]
