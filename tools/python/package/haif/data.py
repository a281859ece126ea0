"""Datasets written by `haif collect` (docs/DATASETS.md) in PyTorch.

A shard is a torch.save-compatible pickle of a dict of tensors, so torch.load reads it: the
module needs no LibTorch of its own. `import haif` imports this file (and torch) only when
haif.load_shard or haif.CollectedDataset is first used."""
import json
import os

SHARD_KEYS = ("format", "image", "action", "collision", "odometry", "pose", "room", "room_tiles", "maze_seed", "policy")
DATASET_FORMAT = "haif-dataset 1"


try:
    import torch
    from torch.utils.data import Dataset
except ImportError as error:
    raise ImportError("haif: reading datasets needs PyTorch (Debian: apt-get install python3-torch)") from error


def load_shard(path):
    """The tensors of one shard as a dict: image uint8 [T, 56, 56, 3], action uint8 [T],
    collision uint8 [T], odometry int16 [T, 3], pose int16 [T, 3], room int16 [T], and the
    int64 [1] scalars format, room_tiles, maze_seed, policy."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such shard")
    try:
        shard = torch.load(path, map_location="cpu")
    except Exception as error:  # torch raises several types for a damaged file
        raise ValueError(f"{path}: not a haif shard ({str(error).splitlines()[0] if str(error) else type(error).__name__})") from None
    if not isinstance(shard, dict):
        raise ValueError(f"{path}: not a haif shard (expected a dict of tensors, got {type(shard).__name__})")
    missing = [key for key in SHARD_KEYS if key not in shard]
    if missing:
        raise ValueError(f"{path}: not a haif shard (missing {', '.join(missing)})")
    if int(shard["format"][0]) != 1:
        raise ValueError(f"{path}: shard format {int(shard['format'][0])}, expected 1")
    return shard


def _read_manifest(folder):
    path = os.path.join(folder, "manifest.json")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{folder}: no manifest.json (not a haif dataset, or `haif collect` has not finished)")
    with open(path) as file:
        manifest = json.load(file)
    if manifest.get("format") != DATASET_FORMAT:
        raise ValueError(f"{path}: format {manifest.get('format')!r}, expected {DATASET_FORMAT!r}")
    return manifest


class CollectedDataset(Dataset):
    """A `haif collect` folder as a torch.utils.data.Dataset.

    window=None: item i is shard i (one whole sequence, a dict as load_shard returns, scalars as
    Python ints). window=L: items are the windows of L consecutive frames, every `stride` frames
    (default L), of every shard in manifest order, each a dict of image, action, collision,
    odometry, pose, room tensors with a leading dimension L plus the shard's scalars; a default
    DataLoader batches them. Shards are read lazily; `cache` recent ones are kept in memory."""

    def __init__(self, folder, window=None, stride=None, cache=2):
        self.folder = os.fspath(folder)
        self.manifest = _read_manifest(self.folder)
        self.shards = self.manifest["shards"]
        if window is not None and window < 1:
            raise ValueError(f"window: expected at least 1 frame, got {window}")
        self.window = window
        self.stride = stride if stride is not None else window
        if self.stride is not None and self.stride < 1:
            raise ValueError(f"stride: expected at least 1 frame, got {self.stride}")
        self._index = []
        if window is not None:
            for shard, entry in enumerate(self.shards):
                for start in range(0, entry["frames"] - window + 1, self.stride):
                    self._index.append((shard, start))
        self._cache_size = max(0, int(cache))
        self._cache = {}

    def __len__(self):
        return len(self.shards) if self.window is None else len(self._index)

    def shard(self, i):
        if i in self._cache:
            return self._cache[i]
        tensors = load_shard(os.path.join(self.folder, self.shards[i]["file"]))
        if self._cache_size:
            if len(self._cache) >= self._cache_size:
                self._cache.pop(next(iter(self._cache)))
            self._cache[i] = tensors
        return tensors

    def __getitem__(self, i):
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"index {i} out of range for a dataset of {len(self)} items")
        if self.window is None:
            return self._with_scalars(dict(self.shard(i)))
        shard, start = self._index[i]
        tensors = self.shard(shard)
        item = {key: tensors[key][start:start + self.window] for key in ("image", "action", "collision", "odometry", "pose", "room")}
        item["start"] = start
        return self._with_scalars(item, tensors)

    @staticmethod
    def _with_scalars(item, tensors=None):
        source = tensors if tensors is not None else item
        for key in ("room_tiles", "maze_seed", "policy"):
            item[key] = int(source[key][0])
        item.pop("format", None)
        return item
