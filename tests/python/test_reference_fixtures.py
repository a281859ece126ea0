"""Every reference fixture case replayed from Python: the same maze, the same agent state,
odometry, motion signal and reward after every action, byte-identical 56x56 views (from the
single env and from the vector env, which renders its views another way) and final map."""
import os
import unittest

import numpy as np

import haif
import support


def cases_or_skip(test):
    names = support.fixture_names()
    if not names:
        support.skip_or_fail(test, f"no reference fixtures in {support.fixture_dir()} (set HAIF_REFERENCE_FIXTURES)")
    support.read_pngs([os.path.join(support.fixture_dir(), name + suffix) for name in names
                       for suffix in (".frames.png", ".final_full.png")])
    return names


def make_kwargs(case):
    return dict(rows=case["rooms_in_row"], cols=case["rooms_in_col"], room_size=case["room_interior_tiles"],
                max_steps=case["max_steps"], seed=case["seed"], terminate_on_goal=False)


class ReferenceFixtures(unittest.TestCase):
    def test_same_maze_for_the_same_config_and_seed(self):
        for name in cases_or_skip(self):
            with self.subTest(case=name):
                case = support.load_fixture(name)
                env = haif.RoomMazeEnv(**make_kwargs(case))
                env.reset()
                maze = env.maze
                self.assertEqual((maze["width"], maze["height"]), (case["width"], case["height"]))
                self.assertEqual(maze["start"], tuple(case["agent_start"]))
                colour, x, y = case["goal"]
                self.assertEqual(maze["goals"][-1], (colour, x, y))
                self.assertEqual(haif.generate_maze(case["seed"], rows=case["rooms_in_row"], cols=case["rooms_in_col"],
                                                    room_size=case["room_interior_tiles"])["start"], maze["start"])

    def test_same_states_and_pixels_along_the_episode(self):
        for name in cases_or_skip(self):
            with self.subTest(case=name):
                case = support.load_fixture(name)
                frames = support.read_png(os.path.join(support.fixture_dir(), name + ".frames.png"))
                steps = case["steps"]
                self.assertEqual(frames.shape, (56 * len(steps), 56, 3))
                env = haif.RoomMazeEnv(**make_kwargs(case), ground_truth=True)
                obs, info = env.reset()
                for t, expected in enumerate(steps):
                    if t > 0:
                        obs, reward, _, _, info = env.step(expected["action"])
                        self.assertAlmostEqual(reward, expected.get("reward", 0.0), places=12, msg=f"step {t}")
                    self.assertEqual(info["pose"], tuple(expected["agent"]), f"step {t}")
                    self.assertEqual(info["odometry"], tuple(expected["pose"]), f"step {t}")
                    self.assertEqual(info["motion"], tuple(expected["vel_ob"]), f"step {t}")
                    differing = int(np.count_nonzero(obs != frames[56 * t:56 * t + 56]))
                    self.assertEqual(differing, 0, f"step {t}: {differing} bytes differ")
                final = support.read_png(os.path.join(support.fixture_dir(), name + ".final_full.png"))
                np.testing.assert_array_equal(env.render(), final)

    def test_vector_env_replays_every_case(self):
        for name in cases_or_skip(self):
            with self.subTest(case=name):
                case = support.load_fixture(name)
                frames = support.read_png(os.path.join(support.fixture_dir(), name + ".frames.png"))
                kwargs = make_kwargs(case)
                # Some cases walk on past the reference's step budget, which would end (and
                # auto-reset) a vector env's episode; rewards are not compared here.
                kwargs["max_steps"] = len(case["steps"]) + 1
                vector = haif.VectorEnv(1, **kwargs)
                obs, info = vector.reset()
                for t, expected in enumerate(case["steps"]):
                    if t > 0:
                        obs, _, _, _, info = vector.step(np.array([expected["action"]]))
                    frame = frames[56 * t:56 * t + 56]
                    self.assertFalse(info["_final_obs"][0], f"step {t}")
                    self.assertEqual(tuple(info["odometry"][0]), tuple(expected["pose"]), f"step {t}")
                    np.testing.assert_array_equal(obs[0], frame, err_msg=f"step {t}")


if __name__ == "__main__":
    unittest.main()
