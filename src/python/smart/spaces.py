"""Observation and action spaces for smart.envs, compatible with Gymnasium's Box and Dict.

Debian 12 has no Gymnasium package. When Gymnasium is installed its own classes are used
(smart.envs imports them first); these stand in for them otherwise, with the same constructor
arguments and the attributes and methods an environment checker or a learner reads: shape, dtype,
low, high, sample(), contains(), seed(). Dict keeps its keys in the order given.
"""
import numpy as np


class Box:
    """A box in R^n: each coordinate bounded by low and high (inclusive), of one dtype."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        if np.issubdtype(self.dtype, np.integer):
            return self._rng.integers(self.low, self.high, size=self.shape, endpoint=True,
                                      dtype=self.dtype)
        low = np.where(np.isfinite(self.low), self.low, -1e6)
        high = np.where(np.isfinite(self.high), self.high, 1e6)
        return self._rng.uniform(low, high, size=self.shape).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, casting="same_kind")
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class Dict:
    """A dict of named spaces; a sample is a dict with the same keys."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.seed(seed)

    def seed(self, seed=None):
        rng = np.random.default_rng(seed)
        for space in self.spaces.values():
            space.seed(int(rng.integers(2**31)) if seed is not None else None)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"
