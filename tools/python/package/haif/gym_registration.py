"""Registers `haif/RoomMaze-v0` with gymnasium where gymnasium is importable.

gymnasium.make() wraps an env in checkers that require a gymnasium.Env subclass, so registration
goes through GymRoomMazeEnv, a thin gymnasium.Env around haif.RoomMazeEnv (a Python call per
step: use haif.RoomMazeEnv or haif.VectorEnv directly where speed matters)."""
ENV_ID = "haif/RoomMaze-v0"


def _gymnasium():
    try:
        import gymnasium
    except ImportError:
        return None
    return gymnasium


def make_gym_env_class(gymnasium):
    from . import RoomMazeEnv

    class GymRoomMazeEnv(gymnasium.Env):
        metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

        def __init__(self, render_mode="rgb_array", **kwargs):
            self.env = RoomMazeEnv(**kwargs)
            self.render_mode = render_mode
            self.action_space = self.env.action_space
            self.observation_space = self.env.observation_space

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self.env.reset(seed=seed, options=options)

        def step(self, action):
            return self.env.step(int(action))

        def render(self):
            return self.env.render()

        def close(self):
            self.env.close()

    return GymRoomMazeEnv


GymRoomMazeEnv = None


def register():
    """Registers the env id once; returns True when gymnasium is there."""
    global GymRoomMazeEnv
    gymnasium = _gymnasium()
    if gymnasium is None:
        return False
    GymRoomMazeEnv = make_gym_env_class(gymnasium)
    if ENV_ID not in gymnasium.envs.registry:
        gymnasium.register(id=ENV_ID, entry_point="haif.gym_registration:GymRoomMazeEnv")
    return True
