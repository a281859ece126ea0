"""haif's room-maze environment from Python (docs/PYTHON.md).

RoomMazeEnv and VectorEnv follow gymnasium's reset/step conventions with numpy observations that
are byte-identical to the C++ (and the reference's) views; load_shard and CollectedDataset read
what `haif collect` writes. gymnasium is optional: where it is importable the envs carry real
gymnasium.spaces and `haif/RoomMaze-v0` is registered.
"""
from . import _haif
from ._haif import Error, generate_maze, load_map
from .spaces import action_space as _action_space, observation_space as _observation_space, batch_space as _batch_space

__all__ = ["RoomMazeEnv", "VectorEnv", "Error", "generate_maze", "load_map", "load_shard", "CollectedDataset",
           "ACTIONS", "TRAINING_SEEDS_END"]

# Action indices of the reference (0..2) plus haif's no-op.
ACTIONS = {"left": 0, "right": 1, "forward": 2, "noop": 3}
# Maze seeds from here on are held out for evaluation: train below it.
TRAINING_SEEDS_END = 100000


class RoomMazeEnv(_haif.RoomMazeEnv):
    """One room maze. RoomMazeEnv(rows=3, cols=3, room_size=4, seed=None, observation="rgb",
    max_steps=None, config=None, map=None, terminate_on_goal=True, copy=True, ground_truth=False).

    reset(seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated,
    truncated, info); render() -> the whole maze (uint8 H x W x 3). info holds odometry, motion,
    collision, step and the maze seed, plus pose, room, visible_cells and open_doors with
    ground_truth=True (evaluation code only). copy=False returns read-only views that the next
    step overwrites (fastest).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    render_mode = "rgb_array"
    spec = None

    @property
    def action_space(self):
        if "_action_space" not in self.__dict__:
            self.__dict__["_action_space"] = _action_space()
        return self.__dict__["_action_space"]

    @property
    def observation_space(self):
        if "_observation_space" not in self.__dict__:
            self.__dict__["_observation_space"] = _observation_space(self.observation_kind)
        return self.__dict__["_observation_space"]

    @property
    def unwrapped(self):
        return self


class VectorEnv(_haif.VectorEnv):
    """n room mazes stepped together by C++ threads. VectorEnv(n, rows=3, cols=3, room_size=4,
    seed=None, observation="rgb", max_steps=None, config=None, map=None, terminate_on_goal=True,
    num_threads=1).

    Env i plays seeds seed+i, seed+i+n, ...; ended episodes reset in the same step, with the last
    observation in info["final_observation"] where info["_final_observation"] is set, and that
    episode's return and length in info["episode_return"], info["episode_length"]. step() and
    reset() return the same preallocated arrays every call: copy what you keep.
    """

    metadata = {"autoreset_mode": "same-step"}

    @property
    def single_action_space(self):
        return _action_space()

    @property
    def single_observation_space(self):
        return _observation_space(self.observation_kind)

    @property
    def action_space(self):
        return _batch_space(self.single_action_space, self.num_envs)

    @property
    def observation_space(self):
        return _batch_space(self.single_observation_space, self.num_envs)


def __getattr__(name):
    # The dataset readers import torch (a second or more): only when asked for.
    if name in ("load_shard", "CollectedDataset"):
        from . import data
        return getattr(data, name)
    raise AttributeError(f"module 'haif' has no attribute '{name}'")


from . import gym_registration as _gym_registration  # noqa: E402  (needs RoomMazeEnv above)

_gym_registration.register()
