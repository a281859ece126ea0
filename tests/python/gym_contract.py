"""The contract gymnasium's env checker (gymnasium.utils.env_checker.check_env) checks, for
haif.RoomMazeEnv and haif.VectorEnv, plus gymnasium's wrappers around them. The same cases run
without gymnasium (test_gymnasium_contract.py imports this file) and, in a fresh interpreter,
with the gymnasium stand-in of standin/ on the path (HAIF_EXPECT_GYMNASIUM=1), where the envs
must be gymnasium's own classes."""
import os
import unittest
from copy import deepcopy

import numpy as np

import haif

WITH_GYMNASIUM = os.environ.get("HAIF_EXPECT_GYMNASIUM") == "1"
KINDS = ("rgb", "symbolic", "both")


def equal(a, b):
    """gymnasium's data_equivalence, exact."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(equal(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(equal(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.all(a == b))
    return a == b


def rng_state(env):
    return deepcopy(env.unwrapped._np_random).bit_generator.state


class EnvContract(unittest.TestCase):
    def make(self, kind="rgb", **kwargs):
        return haif.RoomMazeEnv(rows=2, cols=2, room_size=4, seed=3, observation=kind, max_steps=30, **kwargs)

    def test_base_classes(self):
        env, vector = self.make(), haif.VectorEnv(2)
        if WITH_GYMNASIUM:
            import gymnasium
            import gymnasium.vector
            self.assertIsInstance(env, gymnasium.Env)
            self.assertIsInstance(vector, gymnasium.vector.VectorEnv)
            self.assertIs(haif.AutoresetMode, gymnasium.vector.AutoresetMode)
            self.assertIsInstance(env.action_space, gymnasium.spaces.Discrete)
            self.assertIsInstance(vector.single_observation_space, gymnasium.spaces.Box)
        else:
            self.assertIsInstance(env, haif._base.StandaloneEnv)
            self.assertIsInstance(vector, haif._base.StandaloneVectorEnv)
        self.assertIs(env.unwrapped, env)

    def test_metadata_and_render_mode(self):
        env = self.make()
        self.assertIn(env.render_mode, env.metadata["render_modes"])
        self.assertGreater(env.metadata["render_fps"], 0)
        env.reset(seed=1)
        picture = env.render()
        self.assertEqual((picture.dtype, picture.ndim, picture.shape[2]), (np.uint8, 3, 3))
        self.assertIsNone(self.make(render_mode=None).render_mode)
        with self.assertRaisesRegex(haif.Error, "render_mode: expected 'rgb_array' or None, got 'human'"):
            self.make(render_mode="human")

    def test_every_observation_is_in_the_space(self):
        for kind in KINDS:
            env = self.make(kind)
            env.action_space.seed(0)
            obs, info = env.reset(seed=11)
            self.assertIsInstance(info, dict)
            self.assertIn(obs, env.observation_space)
            ends = 0
            for _ in range(200):
                obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
                self.assertIn(obs, env.observation_space, kind)
                if terminated or truncated:
                    ends += 1
                    obs, info = env.reset()
                    self.assertIn(obs, env.observation_space, kind)
            self.assertGreater(ends, 3, "too few episode ends to test them")

    def test_step_returns_gymnasium_types(self):
        env = self.make()
        env.reset(seed=2)
        result = env.step(2)
        self.assertEqual(len(result), 5)
        obs, reward, terminated, truncated, info = result
        self.assertIsInstance(reward, (float, np.floating))
        self.assertIsInstance(terminated, (bool, np.bool_))
        self.assertIsInstance(truncated, (bool, np.bool_))
        self.assertIsInstance(info, dict)
        self.assertTrue(env.action_space.contains(env.action_space.sample()))

    def test_reset_seed_determinism(self):
        # gymnasium's check_reset_seed_determinism, step by step.
        env = self.make()
        obs_1, _ = env.reset(seed=123)
        self.assertIsNotNone(env.unwrapped._np_random)
        rng_1 = rng_state(env)
        obs_2, _ = env.reset()
        obs_3, _ = env.reset(seed=123)
        rng_3 = rng_state(env)
        obs_4, _ = env.reset()
        self.assertTrue(equal(obs_1, obs_3))
        self.assertTrue(equal(obs_2, obs_4))
        self.assertFalse(equal(obs_1, obs_2), "reset() after reset(seed=123) must move on to another maze")
        self.assertEqual(rng_1, rng_3)
        env.reset(seed=456)
        self.assertNotEqual(rng_state(env), rng_1)
        self.assertEqual(env.np_random.integers(1 << 30), np.random.default_rng(456).integers(1 << 30))

    def test_step_determinism(self):
        # gymnasium's check_step_determinism: the same seed and action give the same step.
        env = self.make("both", ground_truth=True)
        env.action_space.seed(123)
        action = env.action_space.sample()
        env.reset(seed=123)
        first = env.step(action)
        state = rng_state(env)
        env.reset(seed=123)
        second = env.step(action)
        self.assertEqual(rng_state(env), state)
        for a, b in zip(first[:4], second[:4]):
            self.assertTrue(equal(a, b))
        self.assertEqual(first[4].keys(), second[4].keys())
        for key in first[4]:
            self.assertTrue(equal(first[4][key], second[4][key]), key)
        self.assertFalse(first[3], "truncated after one step")

    def test_reset_accepts_options_and_refuses_unknown_ones(self):
        env = self.make()
        env.reset(options={})
        with self.assertRaises(haif.Error):
            env.reset(options={"start": 3})


class VectorContract(unittest.TestCase):
    def test_same_step_autoreset_with_gymnasium_1_keys(self):
        vector = haif.VectorEnv(4, rows=2, cols=2, seed=10, max_steps=12)
        self.assertEqual(vector.metadata["autoreset_mode"], haif.AutoresetMode.SAME_STEP)
        self.assertEqual(vector.metadata["autoreset_mode"].value, "SameStep")
        obs, info = vector.reset(seed=10)
        self.assertIn(obs, vector.observation_space)
        self.assertIn(obs[0], vector.single_observation_space)
        rng = np.random.default_rng(0)
        ended = 0
        for _ in range(40):
            obs, rewards, terminated, truncated, info = vector.step(rng.integers(0, 3, size=4))
            self.assertIn(obs, vector.observation_space)
            done = np.logical_or(terminated, truncated)
            np.testing.assert_array_equal(info["_final_obs"], done)
            np.testing.assert_array_equal(info["_final_info"], done)
            for i in np.flatnonzero(done):
                self.assertIn(info["final_obs"][i], vector.single_observation_space)
                self.assertGreater(info["final_info"]["episode_length"][i], 0)
                self.assertEqual(int(info["step"][i]), 0, "same step: env i already plays its next episode")
                ended += 1
        self.assertGreater(ended, 4)
        self.assertNotIn("final_observation", info)

    def test_reset_seed_determinism(self):
        vector = haif.VectorEnv(3, rows=2, cols=2)
        first = np.array(vector.reset(seed=5)[0])
        state = rng_state(vector)
        vector.reset()
        again = np.array(vector.reset(seed=5)[0])
        np.testing.assert_array_equal(first, again)
        self.assertEqual(rng_state(vector), state)

    def test_close(self):
        vector = haif.VectorEnv(2)
        self.assertFalse(vector.closed)
        vector.close()
        self.assertTrue(vector.closed)


@unittest.skipUnless(WITH_GYMNASIUM, "needs gymnasium (the stand-in)")
class GymnasiumWrappers(unittest.TestCase):
    def test_wrappers_wrap_the_env(self):
        import gymnasium.wrappers
        env = gymnasium.wrappers.RecordEpisodeStatistics(gymnasium.wrappers.TimeLimit(
            haif.RoomMazeEnv(rows=2, cols=2, seed=4), max_episode_steps=6))
        obs, info = env.reset(seed=4)
        self.assertIn(obs, env.observation_space)
        for step in range(6):
            obs, reward, terminated, truncated, info = env.step(2)
        self.assertTrue(truncated)
        self.assertEqual(info["episode"]["l"], 6)
        self.assertIsInstance(env.unwrapped, haif.RoomMazeEnv)

    def test_vector_wrapper_counts_the_same_episodes(self):
        import gymnasium.wrappers
        vector = haif.VectorEnv(3, rows=2, cols=2, seed=20, max_steps=10)
        wrapped = gymnasium.wrappers.VectorRecordEpisodeStatistics(vector)
        wrapped.reset(seed=20)
        checked = 0
        rng = np.random.default_rng(1)
        for _ in range(35):
            _, _, _, _, info = wrapped.step(rng.integers(0, 3, size=3))
            if "_episode" in info:
                for i in np.flatnonzero(info["_episode"]):
                    self.assertEqual(info["episode"]["l"][i], info["final_info"]["episode_length"][i])
                    self.assertAlmostEqual(info["episode"]["r"][i], info["final_info"]["episode_return"][i])
                    checked += 1
        self.assertGreater(checked, 3)

    def test_make_builds_the_env(self):
        import gymnasium
        env = gymnasium.make("haif/RoomMaze-v0", rows=2, cols=2, seed=5)
        self.assertIsInstance(env.unwrapped, haif.RoomMazeEnv)
        self.assertEqual(env.unwrapped.spec.id, "haif/RoomMaze-v0")
        obs, info = env.reset(seed=8)
        self.assertEqual((info["seed"], obs.shape), (8, (56, 56, 3)))
        self.assertEqual(env.step(2)[4]["step"], 1)


if __name__ == "__main__":
    unittest.main()
