#!/usr/bin/env python3
"""A random agent on one room maze: the gymnasium loop, the signals in `info`, and the views.

    PYTHONPATH=build/python /usr/bin/python3 tools/python/examples/random_agent.py"""
import numpy as np

import haif

env = haif.RoomMazeEnv(rows=2, cols=2, room_size=4, seed=7, max_steps=200, ground_truth=True)
rng = np.random.default_rng(0)
for episode in range(3):
    obs, info = env.reset()  # seeds 7, 8, 9: one maze per episode
    total, collisions = 0.0, 0
    while True:
        action = int(rng.choice(3))  # 0 left, 1 right, 2 forward (3, the no-op, is never useful here)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        collisions += info["collision"]
        if terminated or truncated:
            break
    outcome = "reached the white tile" if terminated else "ran out of steps"
    print(f"maze seed {info['seed']}: {outcome} after {info['step']} steps, return {total:.3f}, "
          f"{collisions} collisions, odometry {info['odometry']}, true pose {info['pose']}, room {info['room']}")
print("view", obs.shape, obs.dtype, "| whole maze", env.render().shape)
