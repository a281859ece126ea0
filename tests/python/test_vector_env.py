"""VectorEnv results equal n single envs: the same observations, rewards, episode ends, final
observations, signals and seeds, with 1, 2 and 3 threads, through many same-step auto-resets."""
import unittest

import numpy as np

import haif

N = 6
STEPS = 300
MAX_STEPS = 25  # short episodes: many auto-resets, some of them on a white tile


class SingleEnvs:
    """What a VectorEnv must do, written with n RoomMazeEnvs."""

    def __init__(self, n, seed, **kwargs):
        self.n, self.seed = n, seed
        self.envs = [haif.RoomMazeEnv(seed=seed + i, **kwargs) for i in range(n)]
        self.episodes = [0] * n

    def reset(self):
        return [env.reset(seed=self.seed + i) for i, env in enumerate(self.envs)]

    def step(self, actions):
        results = []
        for i, env in enumerate(self.envs):
            obs, reward, terminated, truncated, info = env.step(int(actions[i]))
            final = None
            if terminated or truncated:
                final = obs
                self.episodes[i] += 1
                # Env i of a vector plays seeds seed + i, seed + i + n, ...
                obs, info = env.reset(seed=self.seed + i + self.episodes[i] * self.n)
            results.append((obs, reward, terminated, truncated, info, final))
        return results


def pick(obs, kind, i):
    return {key: value[i] for key, value in obs.items()} if kind == "both" else obs[i]


class VectorEqualsSingles(unittest.TestCase):
    def compare(self, kind, threads, seed):
        kwargs = dict(rows=2, cols=2, room_size=4, observation=kind, max_steps=MAX_STEPS)
        vector = haif.VectorEnv(N, seed=seed, num_threads=threads, **kwargs)
        singles = SingleEnvs(N, seed, **kwargs)
        obs, info = vector.reset()
        expected = singles.reset()
        rng = np.random.default_rng(seed)
        rewards = terminated = truncated = None  # set by the first step, compared from t = 1
        ends = goals = 0
        for t in range(STEPS + 1):
            for i in range(N):
                e_obs, e_info = expected[i][0], expected[i][-2] if t else expected[i][1]
                np.testing.assert_equal(pick(obs, kind, i), e_obs, err_msg=f"t {t} env {i}")
                self.assertEqual(tuple(info["odometry"][i]), e_info["odometry"])
                self.assertEqual(tuple(info["motion"][i]), e_info["motion"])
                self.assertEqual(bool(info["collision"][i]), e_info["collision"])
                self.assertEqual(int(info["step"][i]), e_info["step"])
                self.assertEqual(int(info["seed"][i]), e_info["seed"])
                if t:
                    _, e_reward, e_term, e_trunc, _, e_final = expected[i]
                    self.assertEqual(rewards[i], e_reward)
                    self.assertEqual((bool(terminated[i]), bool(truncated[i])), (e_term, e_trunc))
                    self.assertEqual(bool(info["_final_obs"][i]), e_final is not None)
                    if e_final is not None:
                        np.testing.assert_equal(pick(info["final_obs"], kind, i), e_final)
                        ends += 1
                        goals += e_term
            if t == STEPS:
                break
            actions = rng.choice(4, size=N, p=[0.2, 0.2, 0.55, 0.05])
            obs, rewards, terminated, truncated, info = vector.step(actions)
            expected = singles.step(actions)
        self.assertGreater(ends, N * STEPS // MAX_STEPS // 2, "too few auto-resets to test them")
        return goals

    def test_rgb_one_two_three_threads(self):
        goals = sum(self.compare("rgb", threads, seed) for threads, seed in [(1, 0), (2, 500), (3, 99990)])
        self.assertGreater(goals, 0, "no episode reached a white tile: `terminated` was never compared true")

    def test_symbolic_and_both(self):
        self.compare("symbolic", 2, 33)
        self.compare("both", 2, 77)

    def test_episode_statistics_and_reset_with_seed(self):
        vector = haif.VectorEnv(4, rows=2, cols=2, seed=10, max_steps=5)
        _, info = vector.reset(seed=1000)
        self.assertEqual(info["seed"].tolist(), [1000, 1001, 1002, 1003])
        self.assertFalse(info["final_obs"].any(), "final views before any end should be zero, not heap garbage")
        total = np.zeros(4)
        for _ in range(5):
            _, rewards, _, truncated, info = vector.step(np.full(4, 1))  # turning: never a goal
            total += rewards
        self.assertTrue(truncated.all())
        self.assertEqual(info["final_info"]["episode_length"].tolist(), [5] * 4)
        self.assertEqual(info["seed"].tolist(), [1004, 1005, 1006, 1007])
        self.assertEqual(info["step"].tolist(), [0] * 4)

    def test_actions_of_any_integer_type(self):
        vector = haif.VectorEnv(3, rows=2, cols=2, seed=4)
        vector.reset()
        for actions in ([2, 1, 0], np.array([2, 2, 2], dtype=np.uint8), np.array([0, 1, 2], dtype=np.int32)):
            vector.step(actions)

    def test_rgb_views_are_read_only(self):
        # A step redraws only the tiles that changed, so a view edited in place would stay wrong.
        vector = haif.VectorEnv(2, rows=2, cols=2, seed=4)
        obs, _ = vector.reset()
        with self.assertRaises(ValueError):
            obs[0, 0, 0, 0] = 1
        copy = np.array(obs)
        copy[0] = 0  # a copy is the user's own
        self.assertEqual(vector.step([2, 2])[0].flags.writeable, False)

    def test_spaces(self):
        vector = haif.VectorEnv(8, observation="rgb")
        obs, _ = vector.reset()
        self.assertEqual(obs.shape, (8, 56, 56, 3))
        self.assertEqual(vector.observation_space.shape, (8, 56, 56, 3))
        self.assertEqual(vector.single_action_space.n, 4)
        self.assertTrue(vector.observation_space.contains(obs))


if __name__ == "__main__":
    unittest.main()
