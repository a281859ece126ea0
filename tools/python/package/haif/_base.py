"""The base classes of haif's envs: gymnasium's own (gymnasium.Env, gymnasium.vector.VectorEnv)
where gymnasium 1.1 or later is importable, so that its wrappers and checkers take haif's envs;
otherwise small stand-ins with the same attributes (metadata, render_mode, spec, np_random,
unwrapped, close, the context manager), so that the envs work the same without it."""
import enum
import operator
import warnings
from typing import TYPE_CHECKING, Any, Dict, Optional

import numpy as np


def _usable_gymnasium() -> Any:
    try:
        import gymnasium
        import gymnasium.vector
    except ImportError:
        return None
    if not hasattr(gymnasium.vector, "AutoresetMode"):
        # gymnasium before 1.1 has no same-step auto-reset for vector envs to declare.
        warnings.warn(f"haif: gymnasium {getattr(gymnasium, '__version__', '?')} is older than 1.1; "
                      "haif's envs do not subclass it", stacklevel=3)
        return None
    return gymnasium


gymnasium = _usable_gymnasium()


class _AutoresetMode(enum.Enum):
    """gymnasium.vector.AutoresetMode's values, for use without gymnasium."""
    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class StandaloneEnv:
    """What haif.RoomMazeEnv takes from gymnasium.Env when gymnasium is not there."""
    metadata: Dict[str, Any] = {}
    render_mode: Optional[str] = None
    spec: Any = None
    _np_random: Optional[np.random.Generator] = None
    _np_random_seed: Optional[int] = None

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Any:
        # As gymnasium.Env.reset: a seed (re)seeds np_random, for the caller's own randomness.
        if seed is not None:
            self._np_random, self._np_random_seed = np.random.default_rng(seed), seed
        return None

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @property
    def np_random_seed(self) -> int:
        return -1 if self._np_random_seed is None else self._np_random_seed

    @property
    def unwrapped(self) -> Any:
        return self

    def close(self) -> None:
        pass

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *args: Any) -> None:
        self.close()


class StandaloneVectorEnv(StandaloneEnv):
    """What haif.VectorEnv takes from gymnasium.vector.VectorEnv when gymnasium is not there."""
    closed = False

    def close(self, **kwargs: Any) -> None:
        self.closed = True


if TYPE_CHECKING:
    EnvBase = StandaloneEnv
    VectorEnvBase = StandaloneVectorEnv
    AutoresetMode = _AutoresetMode
elif gymnasium is not None:
    EnvBase = gymnasium.Env
    VectorEnvBase = gymnasium.vector.VectorEnv
    AutoresetMode = gymnasium.vector.AutoresetMode
else:
    EnvBase = StandaloneEnv
    VectorEnvBase = StandaloneVectorEnv
    AutoresetMode = _AutoresetMode


def seed_for_base(seed: Any) -> Optional[int]:
    """A seed as gymnasium's seeding accepts it (a Python int), or None."""
    return None if seed is None else operator.index(seed)

