import enum
from typing import Generic

from .. import ActType, ObsType, _np_random


class AutoresetMode(enum.Enum):
    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class VectorEnv(Generic[ObsType, ActType]):
    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}
    spec = None
    render_mode = None
    closed = False
    _np_random = None
    _np_random_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, self._np_random_seed = _np_random(seed)

    def close(self, **kwargs):
        if not self.closed:
            self.closed = True

    @property
    def unwrapped(self):
        return self


class VectorWrapper(VectorEnv):
    def __init__(self, env):
        assert isinstance(env, VectorEnv), f"Expected env to be a `gymnasium.vector.VectorEnv` but got {type(env)}"
        self.env = env

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def metadata(self):
        return self.env.metadata

    @property
    def unwrapped(self):
        return self.env.unwrapped
