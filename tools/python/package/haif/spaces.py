"""Action and observation spaces: gymnasium's own where it is importable, otherwise small
stand-ins with the attributes RL code reads (shape, dtype, n, low, high, sample, contains)."""
import numpy as np

from ._base import gymnasium as _gymnasium

VIEW_SHAPE = (56, 56, 3)
SYMBOLIC_SHAPE = (7, 7, 3)
ACTION_COUNT = 4
# The largest index of the symbolic triples: objects 0..10 (agent), colours 0..8, states 0..2.
SYMBOLIC_HIGH = 10


class Discrete:
    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return int(self._rng.integers(self.n))

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    __contains__ = contains

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete:
    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        self.shape = self.nvec.shape
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return self._rng.integers(self.nvec)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and np.issubdtype(x.dtype, np.integer) and bool(np.all((x >= 0) & (x < self.nvec)))

    __contains__ = contains

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"


class Box:
    def __init__(self, low, high, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return self._rng.integers(self.low, self.high, endpoint=True, dtype=self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and x.dtype == self.dtype and bool(np.all((x >= self.low) & (x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict:
    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)

    def sample(self):
        return {key: space.sample() for key, space in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(self.spaces[k].contains(v) for k, v in x.items())

    __contains__ = contains

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v}" for k, v in self.spaces.items()) + ")"


def _module():
    return _gymnasium.spaces if _gymnasium is not None else None


def action_space():
    """Discrete(4): 0 turn left, 1 turn right, 2 forward, 3 no-op."""
    spaces = _module()
    return spaces.Discrete(ACTION_COUNT) if spaces else Discrete(ACTION_COUNT)


def _box(shape, high):
    spaces = _module()
    return spaces.Box(0, high, shape, np.uint8) if spaces else Box(0, high, shape, np.uint8)


def observation_space(kind):
    rgb = _box(VIEW_SHAPE, 255)
    symbolic = _box(SYMBOLIC_SHAPE, SYMBOLIC_HIGH)
    if kind == "rgb":
        return rgb
    if kind == "symbolic":
        return symbolic
    spaces = _module()
    return spaces.Dict({"rgb": rgb, "symbolic": symbolic}) if spaces else Dict({"rgb": rgb, "symbolic": symbolic})


def batch_space(space, n):
    """The space of n stacked samples, as gymnasium.vector.utils.batch_space builds it."""
    if _gymnasium is not None:
        from gymnasium.vector.utils import batch_space as gym_batch_space
        return gym_batch_space(space, n)
    if isinstance(space, Discrete):
        return MultiDiscrete([space.n] * n)
    if isinstance(space, Box):
        return Box(space.low.min(), space.high.max(), (n,) + space.shape, space.dtype)
    return Dict({key: batch_space(sub, n) for key, sub in space.spaces.items()})
