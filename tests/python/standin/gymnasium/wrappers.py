"""gymnasium.wrappers' TimeLimit, RecordEpisodeStatistics, OrderEnforcing (as gymnasium.make
applies it), and the vector RecordEpisodeStatistics, reduced to what they read and write."""
import numpy as np

from . import Wrapper
from .vector import AutoresetMode, VectorWrapper


class OrderEnforcing(Wrapper):
    def __init__(self, env):
        super().__init__(env)
        self._has_reset = False

    def reset(self, *, seed=None, options=None):
        self._has_reset = True
        return super().reset(seed=seed, options=options)

    def step(self, action):
        if not self._has_reset:
            raise RuntimeError("Cannot call env.step() before calling env.reset()")
        return super().step(action)


class TimeLimit(Wrapper):
    def __init__(self, env, max_episode_steps):
        super().__init__(env)
        self._max_episode_steps, self._elapsed_steps = max_episode_steps, None

    def reset(self, *, seed=None, options=None):
        self._elapsed_steps = 0
        return super().reset(seed=seed, options=options)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._elapsed_steps += 1
        if self._elapsed_steps >= self._max_episode_steps:
            truncated = True
        return obs, reward, terminated, truncated, info


class RecordEpisodeStatistics(Wrapper):
    def __init__(self, env):
        super().__init__(env)
        self.episode_returns, self.episode_lengths = 0.0, 0

    def reset(self, *, seed=None, options=None):
        self.episode_returns, self.episode_lengths = 0.0, 0
        return super().reset(seed=seed, options=options)

    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        self.episode_returns += reward
        self.episode_lengths += 1
        if terminated or truncated:
            assert "episode" not in info
            info["episode"] = {"r": self.episode_returns, "l": self.episode_lengths}
        return obs, reward, terminated, truncated, info


class VectorRecordEpisodeStatistics(VectorWrapper):
    """gymnasium.wrappers.vector.RecordEpisodeStatistics: in same-step mode an env that is done
    starts its next episode in the same step, so its counters restart at once."""

    def __init__(self, env):
        super().__init__(env)
        assert env.metadata["autoreset_mode"] in (AutoresetMode.SAME_STEP, AutoresetMode.NEXT_STEP)
        self.returns, self.lengths, self.prev_dones = None, None, None

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        self.returns, self.lengths = np.zeros(self.num_envs), np.zeros(self.num_envs, dtype=int)
        self.prev_dones = np.zeros(self.num_envs, dtype=bool)
        return obs, info

    def step(self, actions):
        obs, rewards, terminations, truncations, infos = self.env.step(actions)
        if self.env.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP:
            self.returns[self.prev_dones], self.lengths[self.prev_dones] = 0, 0
        self.returns += rewards
        self.lengths += 1
        dones = np.logical_or(terminations, truncations)
        if dones.any():
            assert "episode" not in infos
            infos["episode"] = {"r": np.where(dones, self.returns, 0.0), "l": np.where(dones, self.lengths, 0)}
            infos["_episode"] = dones
            if self.env.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP:
                self.returns[dones], self.lengths[dones] = 0, 0
        self.prev_dones = dones
        return obs, rewards, terminations, truncations, infos
