#!/usr/bin/env python3
"""A small policy-gradient agent (REINFORCE with a learned baseline) that learns to reach the
white tile in 2x2 room mazes, on haif.VectorEnv, in PyTorch on the CPU (docs/PYTHON.md).

    PYTHONPATH=build/python /usr/bin/python3 tools/python/examples/reinforce_2x2.py --minutes 5 --log curve.tsv

Each iteration starts n envs on fresh training mazes (seeds below haif.TRAINING_SEEDS_END) and
plays each env's first episode to its end: the white tile (success) or the step budget. The
agent sees only the 7x7 symbolic view (one-hot object, colour, state) and has no memory. At the
end the learned policy and a uniformly random one are evaluated on the same held-out mazes
(seeds from 100000)."""
import argparse
import ctypes
import time

import numpy as np
import torch
from torch import nn

import haif

ACTIONS = 3  # left, right, forward: the no-op never helps
OBJECTS, COLOURS, STATES = 11, 9, 3


def keep_tensor_memory_on_the_heap():
    """tools/main.cpp's mallopt setting: each iteration frees and reallocates tensors of tens of
    MB; served by mmap, every one page-faults afresh (4x slower training on this kind of VM)."""
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return  # not glibc: nothing to tune
    m_trim_threshold, m_mmap_threshold = -1, -3
    libc.mallopt(m_mmap_threshold, 32 << 20)
    libc.mallopt(m_trim_threshold, 256 << 20)


def encode(symbolic):
    """(n, 7, 7, 3) uint8 view -> (n, 7*7*23) float one-hot features."""
    view = torch.from_numpy(symbolic).long()
    parts = [nn.functional.one_hot(view[..., 0], OBJECTS), nn.functional.one_hot(view[..., 1], COLOURS),
             nn.functional.one_hot(view[..., 2], STATES)]
    return torch.cat(parts, dim=-1).flatten(1).float()


class Agent(nn.Module):
    def __init__(self, hidden=128):
        super().__init__()
        self.body = nn.Sequential(nn.Linear(7 * 7 * (OBJECTS + COLOURS + STATES), hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh())
        self.policy = nn.Linear(hidden, ACTIONS)
        self.value = nn.Linear(hidden, 1)

    def forward(self, features):
        h = self.body(features)
        return self.policy(h), self.value(h).squeeze(-1)


def rollout(env, seed, max_steps, act):
    """Plays every env's first episode from `seed`; returns per-step features, actions, rewards,
    a mask of the steps inside first episodes, and which first episodes reached the goal."""
    obs, _ = env.reset(seed=seed)
    n = env.num_envs
    alive = np.ones(n, dtype=bool)
    success = np.zeros(n, dtype=bool)
    features, actions, rewards, masks = [], [], [], []
    for _ in range(max_steps):
        x = encode(obs)
        a = act(x)
        obs, reward, terminated, truncated, _ = env.step(a.numpy())
        features.append(x)
        actions.append(a)
        rewards.append(torch.from_numpy(np.where(alive, reward, 0.0)).float())
        masks.append(torch.from_numpy(alive.copy()))
        success |= alive & terminated
        alive &= ~(terminated | truncated)
        if not alive.any():
            break
    return torch.stack(features), torch.stack(actions), torch.stack(rewards), torch.stack(masks), success


def discounted(rewards, masks, gamma):
    returns = torch.zeros_like(rewards)
    running = torch.zeros(rewards.shape[1])
    for t in reversed(range(rewards.shape[0])):
        running = rewards[t] + gamma * running * masks[t].float()
        returns[t] = running
    return returns


def evaluate(env, first_seed, batches, max_steps, act):
    successes = []
    for b in range(batches):
        successes.append(rollout(env, first_seed + b * env.num_envs, max_steps, act)[4])
    return float(np.concatenate(successes).mean())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=5.0, help="training time (default 5)")
    parser.add_argument("--envs", type=int, default=64)
    parser.add_argument("--max-steps", type=int, default=100, help="step budget of an episode (default 100)")
    parser.add_argument("--torch-threads", type=int, default=1)
    parser.add_argument("--env-threads", type=int, default=1)
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--entropy", type=float, default=0.01)
    parser.add_argument("--eval-batches", type=int, default=16, help="held-out evaluation: batches of --envs mazes")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--log", help="tab-separated learning curve: minutes, iteration, env steps, success, smoothed")
    args = parser.parse_args()

    keep_tensor_memory_on_the_heap()
    torch.set_num_threads(args.torch_threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    env = haif.VectorEnv(args.envs, rows=2, cols=2, room_size=4, observation="symbolic", max_steps=args.max_steps,
                         num_threads=args.env_threads, seed=0)
    agent = Agent()
    optimiser = torch.optim.Adam(agent.parameters(), lr=args.lr)

    def sample(x):
        with torch.no_grad():
            return torch.distributions.Categorical(logits=agent(x)[0]).sample()

    def random_policy(x):
        return torch.from_numpy(rng.integers(0, ACTIONS, size=x.shape[0]))

    log = open(args.log, "w") if args.log else None
    if log:
        log.write("minutes\titeration\tenv_steps\tsuccess\tsuccess_smoothed\n")
    # Iteration k trains on the mazes of seeds k*envs .. k*envs + envs - 1 (wrapping round after
    # ~1500 iterations). The auto-resets after a first episode play seeds up to envs*max_steps
    # further on (masked out of training); the wrap keeps even those below the held-out seeds.
    seed_wrap = haif.TRAINING_SEEDS_END - args.envs * (args.max_steps + 1)
    start, iteration, env_steps, smoothed = time.time(), 0, 0, None
    while time.time() - start < args.minutes * 60:
        seed = (iteration * args.envs) % seed_wrap
        features, actions, rewards, masks, success = rollout(env, seed, args.max_steps, sample)
        returns = discounted(rewards, masks, args.gamma)
        logits, values = agent(features.flatten(0, 1))
        dist = torch.distributions.Categorical(logits=logits)
        mask = masks.flatten().float()
        advantage = returns.flatten() - values.detach()
        advantage = (advantage - (advantage * mask).sum() / mask.sum()) / (advantage[mask > 0].std() + 1e-6)
        policy_loss = -(dist.log_prob(actions.flatten()) * advantage * mask).sum() / mask.sum()
        value_loss = (((values - returns.flatten()) ** 2) * mask).sum() / mask.sum()
        entropy = (dist.entropy() * mask).sum() / mask.sum()
        loss = policy_loss + 0.5 * value_loss - args.entropy * entropy
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()

        iteration += 1
        env_steps += int(masks.sum())
        rate = float(success.mean())
        smoothed = rate if smoothed is None else 0.95 * smoothed + 0.05 * rate
        if log:
            log.write(f"{(time.time() - start) / 60:.3f}\t{iteration}\t{env_steps}\t{rate:.4f}\t{smoothed:.4f}\n")
            log.flush()
        if iteration % 50 == 0:
            print(f"{(time.time() - start) / 60:5.1f} min  iteration {iteration:5d}  env steps {env_steps:9d}  "
                  f"training success {smoothed:.3f}", flush=True)

    held_out = haif.TRAINING_SEEDS_END
    learned = evaluate(env, held_out, args.eval_batches, args.max_steps, sample)
    random = evaluate(env, held_out, args.eval_batches, args.max_steps, random_policy)
    print(f"held-out mazes (seeds from {held_out}, {args.eval_batches * args.envs} mazes, step budget {args.max_steps}): "
          f"success learned {learned:.3f}, random {random:.3f}  ({iteration} iterations, {env_steps} env steps, "
          f"{(time.time() - start) / 60:.1f} min)")


if __name__ == "__main__":
    main()
