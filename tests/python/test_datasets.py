"""A dataset written by `haif collect` read in PyTorch: load_shard gives the schema of
docs/DATASETS.md, every frame equals a Python replay of the shard's maze and actions, and
CollectedDataset serves whole sequences and windows to a DataLoader."""
import json
import os
import subprocess
import unittest

import numpy as np

import haif
import support

try:
    import torch
except ImportError:
    torch = None

COLLECT_CONFIG = {"collect": {"rooms_rows": 2, "rooms_cols": 2, "room_widths": [4, 5], "mazes_per_width": 2, "steps": 30}}


def haif_with_collect():
    binary = os.environ.get("HAIF_BINARY")
    if not binary or not os.path.isfile(binary):
        return None
    # Without LibTorch `haif collect --help` still exits 0 (CLI11 prints the top-level help), so
    # look for the command's own flag.
    probe = subprocess.run([binary, "collect", "--help"], capture_output=True, text=True)
    return binary if probe.returncode == 0 and "--mazes-per-width" in probe.stdout else None


@unittest.skipIf(torch is None, "SKIPPED: PyTorch is not importable (Debian: python3-torch)")
class Datasets(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        binary = haif_with_collect()
        if binary is None:
            raise unittest.SkipTest("SKIPPED: needs a haif binary with `haif collect` (built with LibTorch) in HAIF_BINARY")
        cls.folder = os.path.join(support.scratch_dir("dataset"), "data")
        config = os.path.join(os.path.dirname(cls.folder), "collect.json")
        with open(config, "w") as file:
            json.dump(COLLECT_CONFIG, file)
        subprocess.run([binary, "--log-level", "warn", "collect", "--out", cls.folder, "--config", config], check=True,
                       capture_output=True)

    def test_shards_replay_in_python(self):
        with open(os.path.join(self.folder, "manifest.json")) as file:
            manifest = json.load(file)
        self.assertEqual(len(manifest["shards"]), 4)
        for entry in manifest["shards"]:
            with self.subTest(shard=entry["file"]):
                shard = haif.load_shard(os.path.join(self.folder, entry["file"]))
                frames = entry["frames"]
                self.assertEqual(shard["image"].shape, (frames, 56, 56, 3))
                self.assertEqual(shard["image"].dtype, torch.uint8)
                self.assertEqual(shard["odometry"].dtype, torch.int16)
                self.assertEqual(int(shard["maze_seed"][0]), entry["maze_seed"])
                env = haif.RoomMazeEnv(rows=2, cols=2, room_size=int(shard["room_tiles"][0]), seed=entry["maze_seed"],
                                       terminate_on_goal=False, ground_truth=True)
                obs, info = env.reset()
                actions = shard["action"].numpy()
                self.assertEqual(actions[0], 3)  # frame 0 is the reset, recorded as a no-op
                for t in range(frames):
                    if t > 0:
                        obs, _, _, _, info = env.step(int(actions[t]))
                    np.testing.assert_array_equal(obs, shard["image"][t].numpy(), err_msg=f"frame {t}")
                    self.assertEqual(tuple(shard["odometry"][t].tolist()), info["odometry"])
                    self.assertEqual(tuple(shard["pose"][t].tolist()), info["pose"])
                    self.assertEqual(int(shard["room"][t]), info["room"])
                    self.assertEqual(int(shard["collision"][t]), int(info["collision"]))

    def test_dataset_sequences_and_windows(self):
        sequences = haif.CollectedDataset(self.folder)
        self.assertEqual(len(sequences), 4)
        self.assertEqual(sequences[1]["image"].shape[0], 31)
        self.assertEqual(sequences[-1]["room_tiles"], 5)
        windows = haif.CollectedDataset(self.folder, window=10, stride=5)
        self.assertEqual(len(windows), 4 * 5)  # starts 0, 5, 10, 15, 20 of 31 frames
        item = windows[7]
        whole = sequences[1]
        self.assertEqual(item["start"], 10)
        self.assertTrue(torch.equal(item["image"], whole["image"][10:20]))
        loader = torch.utils.data.DataLoader(windows, batch_size=8, shuffle=False)
        batch = next(iter(loader))
        self.assertEqual(tuple(batch["image"].shape), (8, 10, 56, 56, 3))
        self.assertEqual(tuple(batch["odometry"].shape), (8, 10, 3))
        with self.assertRaises(IndexError):
            windows[len(windows)]

    def test_bad_files(self):
        scratch = support.scratch_dir("bad-shard")
        garbage = os.path.join(scratch, "garbage.pt")
        with open(garbage, "wb") as file:
            file.write(b"not a pickle")
        with self.assertRaisesRegex(ValueError, "garbage.pt: not a haif shard"):
            haif.load_shard(garbage)
        not_dict = os.path.join(scratch, "list.pt")
        torch.save([torch.zeros(1)], not_dict)
        with self.assertRaisesRegex(ValueError, "list.pt: not a haif shard \\(expected a dict of tensors, got list\\)"):
            haif.load_shard(not_dict)
        with self.assertRaisesRegex(FileNotFoundError, "no such shard"):
            haif.load_shard(os.path.join(scratch, "missing.pt"))
        with self.assertRaisesRegex(FileNotFoundError, "no manifest.json"):
            haif.CollectedDataset(scratch)


if __name__ == "__main__":
    unittest.main()
