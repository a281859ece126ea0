"""haif's room-maze environment from Python (docs/PYTHON.md).

RoomMazeEnv and VectorEnv follow gymnasium's reset/step conventions with numpy observations that
are byte-identical to the C++ (and the reference's) views; load_shard and CollectedDataset read
what `haif collect` writes. gymnasium is optional: where gymnasium 1.1 or later is importable,
RoomMazeEnv is a gymnasium.Env, VectorEnv a gymnasium.vector.VectorEnv (same-step auto-reset),
their spaces are gymnasium.spaces, and `haif/RoomMaze-v0` is registered for gymnasium.make.
"""
import os
from typing import TYPE_CHECKING, Any, Dict, Optional, Union

from . import _haif
from . import spaces as _spaces
from ._base import AutoresetMode, EnvBase as _EnvBase, VectorEnvBase as _VectorEnvBase, seed_for_base as _seed_for_base
from ._haif import Error, generate_maze, load_map

if TYPE_CHECKING:
    from .data import CollectedDataset, load_shard

__all__ = ["RoomMazeEnv", "VectorEnv", "Error", "generate_maze", "load_map", "load_shard", "CollectedDataset",
           "ACTIONS", "TRAINING_SEEDS_END", "AutoresetMode", "__version__"]

__version__: str = _haif.__version__

# Action indices of the reference (0..2) plus haif's no-op.
ACTIONS = {"left": 0, "right": 1, "forward": 2, "noop": 3}
# Maze seeds from here on are held out for evaluation: train below it.
TRAINING_SEEDS_END = 100000

Config = Union[None, Dict[str, Any], str, "os.PathLike[str]"]
MapPath = Union[None, str, "os.PathLike[str]"]


class RoomMazeEnv(_haif.RoomMazeEnv, _EnvBase):
    """One room maze (a gymnasium.Env where gymnasium is importable).

    reset(seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated,
    truncated, info); render() -> the whole maze from above (uint8 H x W x 3), whatever
    render_mode says ("rgb_array", the default, or None; gymnasium's wrappers read it). info holds
    odometry, motion, collision, step and the maze seed, plus pose, room, visible_cells and
    open_doors with ground_truth=True (evaluation code only). copy=False returns read-only views
    that the next step overwrites (fastest). perturb="moderate" (or "noise=16,drop=0.05", ...)
    perturbs the RGB view, odometry and motion as the harness does (docs/ROBUSTNESS.md).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    spec = None

    def __init__(self, rows: Optional[int] = None, cols: Optional[int] = None, room_size: Optional[int] = None,
                 seed: Optional[int] = None, observation: str = "rgb", max_steps: Optional[int] = None,
                 config: Config = None, map: MapPath = None, terminate_on_goal: bool = True, copy: bool = True,
                 ground_truth: bool = False, perturb: Optional[str] = None, render_mode: Optional[str] = "rgb_array") -> None:
        if render_mode not in (None, "rgb_array"):
            raise Error(f"render_mode: expected 'rgb_array' or None, got {render_mode!r}")
        _haif.RoomMazeEnv.__init__(self, rows, cols, room_size, seed, observation, max_steps, config, map,
                                   terminate_on_goal, copy, ground_truth, perturb)
        self.render_mode = render_mode
        self.action_space = _spaces.action_space()
        self.observation_space = _spaces.observation_space(self.observation_kind)

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Any:
        """Starts the episode on the maze of `seed`, or on the next seed (the last one + 1); a seed
        also seeds np_random, as gymnasium.Env.reset does. -> (obs, info)"""
        result = _haif.RoomMazeEnv.reset(self, seed, options)
        _EnvBase.reset(self, seed=_seed_for_base(seed))
        return result


class VectorEnv(_haif.VectorEnv, _VectorEnvBase):
    """n room mazes stepped together by C++ threads (a gymnasium.vector.VectorEnv where gymnasium
    is importable). VectorEnv(n, rows=3, cols=3, room_size=4, seed=None, observation="rgb",
    max_steps=None, config=None, map=None, terminate_on_goal=True, num_threads=1, perturb=None).

    Env i plays seeds seed+i, seed+i+n, ...; ended episodes reset in the same step
    (AutoresetMode.SAME_STEP): the last observation is in info["final_obs"] and that episode's
    return and length in info["final_info"]["episode_return"], ["episode_length"], where
    info["_final_obs"] is set. step() and reset() return the same preallocated arrays every call:
    copy what you keep.
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}
    spec = None

    def __init__(self, n: int, rows: Optional[int] = None, cols: Optional[int] = None, room_size: Optional[int] = None,
                 seed: Optional[int] = None, observation: str = "rgb", max_steps: Optional[int] = None,
                 config: Config = None, map: MapPath = None, terminate_on_goal: bool = True, num_threads: int = 1,
                 perturb: Optional[str] = None) -> None:
        _haif.VectorEnv.__init__(self, n, rows, cols, room_size, seed, observation, max_steps, config, map,
                                 terminate_on_goal, num_threads, perturb)
        self.render_mode = None
        self.closed = False
        self.single_action_space = _spaces.action_space()
        self.single_observation_space = _spaces.observation_space(self.observation_kind)
        self.action_space = _spaces.batch_space(self.single_action_space, self.num_envs)
        self.observation_space = _spaces.batch_space(self.single_observation_space, self.num_envs)

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Any:
        """Resets every env (env i on the maze of seed + i when a seed is given). -> (obs, info)"""
        result = _haif.VectorEnv.reset(self, seed, options)
        _VectorEnvBase.reset(self, seed=_seed_for_base(seed))
        return result

    def close(self, **kwargs: Any) -> None:
        self.closed = True


def __getattr__(name: str) -> Any:
    # The dataset readers import torch (a second or more): only when asked for.
    if name in ("load_shard", "CollectedDataset"):
        from . import data
        return getattr(data, name)
    raise AttributeError(f"module 'haif' has no attribute '{name}'")


from . import gym_registration as _gym_registration  # noqa: E402  (needs RoomMazeEnv above)

_gym_registration.register()
