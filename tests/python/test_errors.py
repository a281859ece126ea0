"""Bad arguments raise Python exceptions (haif.Error, a ValueError) carrying the C++ error's
one-line message; the interpreter survives and the env stays usable."""
import os
import unittest

import numpy as np

import haif
import support


class Errors(unittest.TestCase):
    def assertHaifError(self, message, function, *args, **kwargs):
        with self.assertRaises(haif.Error) as caught:
            function(*args, **kwargs)
        text = str(caught.exception)
        self.assertNotIn("\n", text)
        self.assertEqual(text, message)
        return text

    def test_config_errors_carry_the_cpp_message(self):
        for rows, cols, room_size in [(0, 3, 4), (3, 11, 4), (3, 3, 2), (3, 3, 13)]:
            with self.subTest(rows=rows, cols=cols, room_size=room_size):
                cpp = support.reference("config", rows, cols, room_size).decode().strip()
                self.assertNotEqual(cpp, "ok")
                self.assertHaifError(cpp, haif.RoomMazeEnv, rows=rows, cols=cols, room_size=room_size)
                self.assertHaifError(cpp, haif.VectorEnv, 2, rows=rows, cols=cols, room_size=room_size)
        self.assertEqual(support.reference("config", 2, 2, 4).decode().strip(), "ok")

    def test_bad_values(self):
        self.assertHaifError("observation: expected 'rgb', 'symbolic' or 'both', got 'pixels'", haif.RoomMazeEnv,
                             observation="pixels")
        self.assertHaifError("seed: expected a non-negative integer, got -1", haif.RoomMazeEnv, seed=-1)
        self.assertHaifError("max_steps: expected at least 1, got 0", haif.RoomMazeEnv, max_steps=0)
        self.assertHaifError("n: expected at least 1 environment, got 0", haif.VectorEnv, 0)
        self.assertHaifError("num_threads: expected 1..32, got 0", haif.VectorEnv, 2, num_threads=0)
        self.assertHaifError("num_threads: expected 1..32, got 33", haif.VectorEnv, 2, num_threads=33)
        self.assertHaifError("config.room_tile: unknown key (did you mean 'room_tiles'?)", haif.RoomMazeEnv,
                             config={"room_tile": 5})
        self.assertHaifError("map loads a whole maze: it cannot be combined with rows, cols, room_size or config",
                             haif.RoomMazeEnv, rows=2, map=os.path.join(support.SOURCE_DIR, "env", "maps", "aliased_2x2.map"))

    def test_config_dict_and_file(self):
        env = haif.RoomMazeEnv(config={"rooms_rows": 2, "rooms_cols": 3, "room_tiles": 5}, seed=1)
        self.assertEqual(env.maze["width"], haif.generate_maze(1, rows=2, cols=3, room_size=5)["width"])
        path = os.path.join(support.scratch_dir("config"), "maze.json")
        with open(path, "w") as file:
            file.write('{"maze": {"rooms_rows": 2, "rooms_cols": 2, "max_steps": 9}}')
        env = haif.RoomMazeEnv(config=path, rows=1)  # keywords override the file
        self.assertEqual(env.max_steps, 9)
        self.assertEqual(len(env.maze["rooms"]), 2)
        bare = os.path.join(os.path.dirname(path), "bare.json")
        with open(bare, "w") as file:
            file.write('{"rooms_rows": 1, "rooms_cols": 2}')
        self.assertEqual(len(haif.RoomMazeEnv(config=bare).maze["rooms"]), 2)
        with open(bare, "w") as file:
            file.write('{"rooms": 2}')
        self.assertHaifError(f"{bare}.rooms: unknown key", haif.RoomMazeEnv, config=bare)
        self.assertHaifError("config: expected None, a dict of maze keys or the path of a JSON file", haif.RoomMazeEnv, config=5)

    def test_missing_files(self):
        with self.assertRaises(haif.Error) as caught:
            haif.RoomMazeEnv(map="/nonexistent/maze.map")
        self.assertIn("/nonexistent/maze.map", str(caught.exception))
        with self.assertRaises(haif.Error) as caught:
            haif.load_map("/nonexistent/maze.map")
        self.assertIn("/nonexistent/maze.map", str(caught.exception))

    def test_bad_actions_leave_the_env_usable(self):
        env = haif.RoomMazeEnv(rows=2, cols=2, seed=0)
        env.reset()
        self.assertHaifError("action: expected 0 (left), 1 (right), 2 (forward) or 3 (no-op), got 4", env.step, 4)
        self.assertHaifError("action: expected 0 (left), 1 (right), 2 (forward) or 3 (no-op), got -1", env.step, -1)
        with self.assertRaises(TypeError):
            env.step("forward")
        self.assertHaifError("options: unknown key 'start' (reset takes no options yet)", env.reset, options={"start": 1})
        self.assertEqual(env.step(2)[4]["step"], 1)

        vector = haif.VectorEnv(3, rows=2, cols=2, seed=0, num_threads=2)
        vector.reset()
        self.assertHaifError("actions: expected shape (3,), got (2,)", vector.step, [1, 2])
        self.assertHaifError("actions: expected shape (3,), got (3, 1)", vector.step, np.zeros((3, 1), dtype=np.int64))
        self.assertHaifError("actions: expected integers, got an array of dtype float64", vector.step, np.array([1.0, 2.0, 0.5]))
        self.assertHaifError("actions[1]: expected 0 (left), 1 (right), 2 (forward) or 3 (no-op), got 9", vector.step, [0, 9, 1])
        _, _, _, _, info = vector.step([2, 2, 2])
        self.assertEqual(info["step"].tolist(), [1, 1, 1])

    def test_error_is_a_value_error(self):
        self.assertTrue(issubclass(haif.Error, ValueError))


if __name__ == "__main__":
    unittest.main()
