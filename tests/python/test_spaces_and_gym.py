"""Spaces without gymnasium (Debian has no package), and a gymnasium too old to subclass (before
1.1) left alone with a warning. gymnasium 1.1+ itself: test_gymnasium_contract.py."""
import os
import subprocess
import sys
import textwrap
import unittest

import numpy as np

import haif
import support

# gymnasium before 1.1 (no vector.AutoresetMode): haif says so and keeps its own classes.
OLD_GYMNASIUM = {
    "gymnasium/__init__.py": "__version__ = '0.29.1'\nfrom . import vector\n",
    "gymnasium/vector/__init__.py": "",
}

CHECK_OLD = """
    import warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        import haif
    assert any("gymnasium 0.29.1 is older than 1.1" in str(w.message) for w in caught), [str(w.message) for w in caught]
    assert isinstance(haif.RoomMazeEnv(), haif._base.StandaloneEnv)
    assert type(haif.RoomMazeEnv().action_space).__module__ == "haif.spaces"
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


class OldGymnasium(unittest.TestCase):
    def test_gymnasium_before_1_1_is_not_used(self):
        root = support.scratch_dir("gymnasium")
        for path, text in OLD_GYMNASIUM.items():
            full = os.path.join(root, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w") as file:
                file.write(text)
        environment = dict(os.environ, PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
        result = subprocess.run([sys.executable, "-c", textwrap.dedent(CHECK_OLD)], capture_output=True, text=True, env=environment)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.strip(), "ok")


if __name__ == "__main__":
    unittest.main()
