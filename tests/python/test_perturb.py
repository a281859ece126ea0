"""perturb= on RoomMazeEnv and VectorEnv (docs/ROBUSTNESS.md): deterministic per maze seed, only
the RGB view (and, with drift, odometry and motion) changes, the two env classes show the same
perturbed pixels, and bad text raises haif.Error with the C++ one-line message."""
import unittest

import numpy as np

import haif


def actions(n, seed=3):
    return np.random.default_rng(seed).integers(0, 3, size=n).tolist()


class Perturbed(unittest.TestCase):
    def episode(self, **kwargs):
        env = haif.RoomMazeEnv(rows=2, cols=2, observation="both", ground_truth=True, **kwargs)
        obs, info = env.reset(seed=100000)
        steps = [(obs, info)]
        for a in actions(150):
            obs, _, _, _, info = env.step(a)
            steps.append((obs, info))
        return steps

    def test_same_seed_same_bytes(self):
        a = self.episode(perturb="moderate")
        b = self.episode(perturb="moderate")
        for (oa, ia), (ob, ib) in zip(a, b):
            np.testing.assert_array_equal(oa["rgb"], ob["rgb"])
            self.assertEqual(ia["odometry"], ib["odometry"])

    def test_views_change_only_the_rgb(self):
        clean = self.episode()
        views = self.episode(perturb="views=severe")
        differing = 0
        for (oc, ic), (ov, iv) in zip(clean, views):
            np.testing.assert_array_equal(oc["symbolic"], ov["symbolic"])
            for key in ("pose", "room", "odometry", "motion", "collision", "step"):
                self.assertEqual(ic[key], iv[key], key)
            differing += int(not np.array_equal(oc["rgb"], ov["rgb"]))
        self.assertEqual(differing, len(clean))

    def test_drift_changes_only_odometry_and_motion(self):
        clean = self.episode()
        drifted = self.episode(perturb="drift=severe,slip=0.3")
        differing = 0
        for (oc, ic), (od, idr) in zip(clean, drifted):
            np.testing.assert_array_equal(oc["rgb"], od["rgb"])
            np.testing.assert_array_equal(oc["symbolic"], od["symbolic"])
            self.assertEqual(ic["pose"], idr["pose"])
            self.assertEqual(ic["collision"], idr["collision"])
            differing += int(ic["odometry"] != idr["odometry"])
        self.assertGreater(differing, 0)

    def test_no_perturbation_is_the_clean_env(self):
        for (oc, ic), (on, inone) in zip(self.episode(), self.episode(perturb="none")):
            np.testing.assert_array_equal(oc["rgb"], on["rgb"])
            self.assertEqual(ic["odometry"], inone["odometry"])

    def test_vector_env_shows_the_single_envs_pixels(self):
        n, seed, max_steps = 2, 100000, 20
        vector = haif.VectorEnv(n, rows=2, cols=2, seed=seed, max_steps=max_steps, perturb="moderate")
        singles = [haif.RoomMazeEnv(rows=2, cols=2, seed=seed + i, max_steps=max_steps, perturb="moderate") for i in range(n)]
        obs, info = vector.reset(seed=seed)
        expected = [env.reset(seed=seed + i) for i, env in enumerate(singles)]
        for i in range(n):
            np.testing.assert_array_equal(obs[i], expected[i][0])
        episode_seeds = [seed + i for i in range(n)]
        for t, a in enumerate(actions(50, seed=9)):
            obs, _, terminated, truncated, info = vector.step(np.full(n, a))
            for i, env in enumerate(singles):
                single, _, s_term, s_trunc, s_info = env.step(a)
                if s_term or s_trunc:
                    np.testing.assert_array_equal(info["final_obs"][i], single)
                    episode_seeds[i] += n
                    single, s_info = env.reset(seed=episode_seeds[i])
                np.testing.assert_array_equal(obs[i], single, f"env {i}, step {t}")
                self.assertEqual(tuple(info["odometry"][i]), s_info["odometry"])

    def test_bad_text_is_one_line(self):
        for make in (lambda: haif.RoomMazeEnv(perturb="noise=80"), lambda: haif.VectorEnv(2, perturb="noise=80")):
            with self.assertRaises(haif.Error) as caught:
                make()
            self.assertEqual(str(caught.exception), "perturb: noise=80 is outside 0..64 (pixel noise sigma, of 255)")
        with self.assertRaises(haif.Error) as caught:
            haif.RoomMazeEnv(perturb="loud")
        self.assertTrue(str(caught.exception).startswith("perturb: 'loud' is not a level"))


if __name__ == "__main__":
    unittest.main()
