"""Registers `haif/RoomMaze-v0` with gymnasium where gymnasium is usable (haif._base), so that
gymnasium.make("haif/RoomMaze-v0", rows=2, cols=2) builds a haif.RoomMazeEnv (a gymnasium.Env
there) inside gymnasium's usual wrappers."""
from ._base import gymnasium

ENV_ID = "haif/RoomMaze-v0"


def register() -> bool:
    """Registers the env id once; returns True when gymnasium is there."""
    if gymnasium is None:
        return False
    if ENV_ID not in gymnasium.envs.registry:
        # The env sets its own step budget (max_steps) and truncates itself: no TimeLimit here.
        gymnasium.register(id=ENV_ID, entry_point="haif:RoomMazeEnv")
    return True
