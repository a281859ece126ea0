"""Spaces without gymnasium (Debian has no package), and registration as haif/RoomMaze-v0 with
gymnasium's own spaces where it is importable: checked against a stand-in gymnasium package
that records what haif asks of it, in a fresh interpreter."""
import os
import subprocess
import sys
import textwrap
import unittest

import numpy as np

import haif
import support

FAKE_GYMNASIUM = {
    "gymnasium/__init__.py": """
        from . import spaces, envs
        class Env:
            def reset(self, *, seed=None, options=None):
                self.reset_seed = seed
        def register(id, entry_point, **kwargs):
            envs.registry[id] = entry_point
        """,
    "gymnasium/envs.py": "registry = {}\n",
    "gymnasium/spaces.py": """
        class Space:
            def __init__(self, *args):
                self.args = args
        class Box(Space):
            pass
        class Discrete(Space):
            pass
        class Dict(Space):
            pass
        """,
    "gymnasium/vector/__init__.py": "",
    "gymnasium/vector/utils.py": "def batch_space(space, n):\n    return ('batched', space, n)\n",
}

CHECK = """
    import importlib, gymnasium, haif
    entry = gymnasium.envs.registry["haif/RoomMaze-v0"]
    module, name = entry.split(":")
    cls = getattr(importlib.import_module(module), name)
    env = cls(rows=2, cols=2, seed=5)
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.action_space, gymnasium.spaces.Discrete) and env.action_space.args == (4,)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    obs, info = env.reset(seed=8)
    assert env.reset_seed == 8 and info["seed"] == 8 and obs.shape == (56, 56, 3)
    obs, reward, terminated, truncated, info = env.step(2)
    assert info["step"] == 1
    assert isinstance(haif.RoomMazeEnv(observation="both").observation_space, gymnasium.spaces.Dict)
    assert haif.VectorEnv(3).action_space[0] == "batched"
    print("ok")
    """


class SpacesWithoutGymnasium(unittest.TestCase):
    def test_spaces_describe_the_observations(self):
        for kind, shape in [("rgb", (56, 56, 3)), ("symbolic", (7, 7, 3))]:
            env = haif.RoomMazeEnv(rows=2, cols=2, seed=1, observation=kind)
            obs, _ = env.reset()
            self.assertEqual(env.observation_space.shape, shape)
            self.assertEqual(env.observation_space.dtype, np.uint8)
            self.assertTrue(env.observation_space.contains(obs))
            self.assertTrue(env.observation_space.contains(env.observation_space.sample()))
        env = haif.RoomMazeEnv(observation="both")
        obs, _ = env.reset()
        self.assertTrue(env.observation_space.contains(obs))
        self.assertFalse(env.observation_space.contains({"rgb": obs["rgb"]}))
        self.assertEqual(env.action_space.n, 4)
        self.assertTrue(env.action_space.contains(env.action_space.sample()))
        self.assertFalse(env.action_space.contains(4))
        symbolic = haif.RoomMazeEnv(observation="symbolic").observation_space
        self.assertFalse(symbolic.contains(np.full((7, 7, 3), 11, dtype=np.uint8)))
        self.assertEqual(haif.VectorEnv(5).action_space.shape, (5,))


class GymnasiumRegistration(unittest.TestCase):
    def test_registers_and_uses_gymnasium_spaces(self):
        root = support.scratch_dir("gymnasium")
        for path, text in FAKE_GYMNASIUM.items():
            full = os.path.join(root, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w") as file:
                file.write(textwrap.dedent(text))
        environment = dict(os.environ, PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
        result = subprocess.run([sys.executable, "-c", textwrap.dedent(CHECK)], capture_output=True, text=True, env=environment)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.strip(), "ok")


if __name__ == "__main__":
    unittest.main()
