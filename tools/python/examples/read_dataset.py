#!/usr/bin/env python3
"""Reads a `haif collect` dataset folder into PyTorch: one shard, then windows through a DataLoader.

    ./build/haif collect --out data/small --mazes-per-width 2 --steps 60
    PYTHONPATH=build/python /usr/bin/python3 tools/python/examples/read_dataset.py data/small"""
import sys

import torch

import haif

folder = sys.argv[1] if len(sys.argv) > 1 else "data/ego-train"
dataset = haif.CollectedDataset(folder, window=16, stride=8)
print(f"{folder}: {len(dataset.shards)} sequences, {len(dataset)} windows of 16 frames")
first = haif.load_shard(f"{folder}/{dataset.shards[0]['file']}")
print({key: (tuple(value.shape), str(value.dtype)) for key, value in first.items()})

loader = torch.utils.data.DataLoader(dataset, batch_size=32, shuffle=True, num_workers=0)
batch = next(iter(loader))
images = batch["image"].permute(0, 1, 4, 2, 3).float() / 255  # (B, T, 3, 56, 56) for a conv net
print("batch", tuple(images.shape), "actions", tuple(batch["action"].shape), "odometry", tuple(batch["odometry"].shape))
