"""Python and C++ give the same episode for the same seed and actions: every step's RGB and
symbolic views (by sha256), odometry, motion, collision, reward, step budget and true pose,
against haif_py_reference, which plays the episode with the C++ library alone."""
import os
import unittest

import numpy as np

import haif
import support

ACTIONS = 160


def actions_for(seed):
    # Forward-biased so that episodes leave the first room and meet doors, walls and goals.
    rng = np.random.default_rng(seed)
    return "".join(str(a) for a in rng.choice(4, size=ACTIONS, p=[0.2, 0.2, 0.55, 0.05]))


def python_episode(env, actions):
    obs, info = env.reset()
    lines = [fields(obs, info, 0.0, False)]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(int(a))
        lines.append(fields(obs, info, reward, truncated))
    return lines


def fields(obs, info, reward, done):
    return (str(info["step"]), support.sha256(obs["rgb"]), support.sha256(obs["symbolic"]), *map(str, info["odometry"]),
            *map(str, info["motion"]), str(int(info["collision"])), repr(float(reward)), str(int(done)), *map(str, info["pose"]))


def normalise(reference_lines):
    # %.17g and repr() spell the same double differently ("0" vs "0.0"): compare as floats.
    return [line[:9] + (repr(float(line[9])),) + line[10:] for line in reference_lines]


class CppParity(unittest.TestCase):
    def check(self, env, reference_args, actions):
        ours = python_episode(env, actions)
        theirs = normalise(support.reference_episode(*reference_args, actions))
        self.assertEqual(len(ours), len(theirs))
        for t, (a, b) in enumerate(zip(ours, theirs)):
            self.assertEqual(a, b, f"step {t}")

    def test_generated_mazes(self):
        # The step budget of 100 is reached in every episode, so `done` is compared too.
        for rows, cols, room_size, seed in [(2, 2, 4, 0), (2, 2, 4, 100001), (3, 3, 4, 218), (3, 4, 5, 7), (1, 3, 6, 3), (4, 2, 8, 11)]:
            with self.subTest(layout=f"{rows}x{cols}", room_size=room_size, seed=seed):
                env = haif.RoomMazeEnv(rows=rows, cols=cols, room_size=room_size, seed=seed, max_steps=100,
                                       observation="both", terminate_on_goal=False, ground_truth=True)
                self.check(env, ("episode", rows, cols, room_size, seed, 100), actions_for(seed))

    def test_reward_on_the_white_tile(self):
        # A 1x1 maze of 3-tile rooms: a forward-biased walk finds the goal within the episode.
        found = False
        for seed in range(20):
            env = haif.RoomMazeEnv(rows=1, cols=1, room_size=3, seed=seed, observation="both", terminate_on_goal=False,
                                   ground_truth=True)
            actions = actions_for(seed)
            self.check(env, ("episode", 1, 1, 3, seed, 0), actions)
            env.reset()
            found = found or any(env.step(int(a))[1] > 0 for a in actions)
            if found and seed >= 2:
                break
        self.assertTrue(found, "no walk reached a white tile: the reward check compared only zeros")

    def test_map_file(self):
        path = os.path.join(support.SOURCE_DIR, "env", "maps", "aliased_2x2.map")
        env = haif.RoomMazeEnv(map=path, observation="both", terminate_on_goal=False, ground_truth=True)
        self.check(env, ("map-episode", path), actions_for(5))
        self.assertEqual(haif.load_map(path)["start"], env.maze["start"])

    def test_rgb_and_symbolic_modes_give_the_both_mode_arrays(self):
        both = haif.RoomMazeEnv(rows=2, cols=2, seed=9, observation="both")
        rgb = haif.RoomMazeEnv(rows=2, cols=2, seed=9, observation="rgb", copy=False)
        symbolic = haif.RoomMazeEnv(rows=2, cols=2, seed=9, observation="symbolic")
        results = [e.reset() for e in (both, rgb, symbolic)]
        for a in actions_for(9):
            obs_both = results[0][0]
            np.testing.assert_array_equal(obs_both["rgb"], results[1][0])
            np.testing.assert_array_equal(obs_both["symbolic"], results[2][0])
            results = [e.step(int(a)) for e in (both, rgb, symbolic)]

    def test_reset_seeds_follow_the_cpp_mazes(self):
        env = haif.RoomMazeEnv(rows=2, cols=2, seed=40)
        seeds = [env.reset()[1]["seed"], env.reset()[1]["seed"], env.reset(seed=7)[1]["seed"], env.reset()[1]["seed"]]
        self.assertEqual(seeds, [40, 41, 7, 8])
        first = env.reset(seed=12)[0].copy()
        self.assertEqual(env.maze["start"], haif.generate_maze(12, rows=2, cols=2)["start"])
        env.step(2)
        np.testing.assert_array_equal(env.reset(seed=12)[0], first)

    def test_copy_false_returns_read_only_views_that_outlive_the_env(self):
        env = haif.RoomMazeEnv(seed=3, copy=False)
        view, _ = env.reset()
        self.assertFalse(view.flags.writeable)
        before = view.copy()
        env.step(2)
        env.step(1)
        self.assertFalse(np.array_equal(view, before), "a view should follow the env's observation")
        after = view.copy()
        del env
        np.testing.assert_array_equal(view, after)


if __name__ == "__main__":
    unittest.main()
