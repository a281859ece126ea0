from .. import spaces


def batch_space(space, n):
    if isinstance(space, spaces.Discrete):
        return spaces.MultiDiscrete([space.n] * n)
    if isinstance(space, spaces.Box):
        return spaces.Box(space.low.min(), space.high.max(), (n,) + space.shape, space.dtype)
    return spaces.Dict({key: batch_space(sub, n) for key, sub in space.spaces.items()})
