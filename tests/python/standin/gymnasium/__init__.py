"""Stand-in for gymnasium >= 1.1 (see ../README.md)."""
from typing import Generic, TypeVar

import numpy as np

# gymnasium's Env and VectorEnv are Generic classes: haif's compiled classes must mix with that.
ObsType = TypeVar("ObsType")
ActType = TypeVar("ActType")

__version__ = "1.1.0-standin"


def _np_random(seed):
    # gymnasium.utils.seeding.np_random: a non-negative Python int, or None.
    if seed is not None and not (isinstance(seed, int) and seed >= 0):
        from .error import Error
        raise Error(f"Seed must be a python integer, actual type: {type(seed)}")
    seed_seq = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seed_seq)), seed_seq.entropy


class Env(Generic[ObsType, ActType]):
    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None
    _np_random_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, self._np_random_seed = _np_random(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, self._np_random_seed = _np_random(None)
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass


class Wrapper(Env):
    def __init__(self, env):
        assert isinstance(env, Env), f"Expected env to be a `gymnasium.Env` but got {type(env)}"
        self.env = env

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def unwrapped(self):
        return self.env.unwrapped

    @property
    def action_space(self):
        return self.env.action_space

    @property
    def observation_space(self):
        return self.env.observation_space

    @property
    def metadata(self):
        return self.env.metadata

    @property
    def render_mode(self):
        return self.env.render_mode

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        return self.env.step(action)

    def render(self):
        return self.env.render()


def register(id, entry_point, **kwargs):
    from . import envs
    envs.registry[id] = envs.EnvSpec(id, entry_point, kwargs)


def make(id, **kwargs):
    import importlib
    from . import envs, wrappers
    spec = envs.registry[id]
    module, name = spec.entry_point.split(":")
    env = getattr(importlib.import_module(module), name)(**kwargs)
    env.unwrapped.spec = spec
    return wrappers.OrderEnforcing(env)


# Last: the submodules use the names above.
from . import envs, error, spaces, vector, wrappers  # noqa: E402,F401
