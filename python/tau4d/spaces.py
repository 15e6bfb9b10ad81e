"""Spaces for ParallelEnv: gymnasium.spaces.Box when gymnasium is importable, else a Box with the
same shape, dtype, low, high, sample(), contains() and seed() (gymnasium is not in Debian 12)."""
import numpy as _np

try:  # pragma: no cover - depends on what is installed
    from gymnasium.spaces import Box as _GymnasiumBox
except ImportError:  # pragma: no cover
    _GymnasiumBox = None


class Box:
    """A box in R^n: low <= x <= high per element, shape `shape`, dtype `dtype`."""

    def __init__(self, low, high, shape, dtype=_np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = _np.dtype(dtype)
        self.low = _np.full(self.shape, low, dtype=self.dtype)
        self.high = _np.full(self.shape, high, dtype=self.dtype)
        self.np_random = _np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = _np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform in the box where it is bounded, standard normal where it is not."""
        bounded = _np.isfinite(self.low) & _np.isfinite(self.high)
        x = self.np_random.standard_normal(self.shape)
        x[bounded] = self.np_random.uniform(self.low[bounded], self.high[bounded])
        return x.astype(self.dtype)

    def contains(self, x):
        x = _np.asarray(x)
        return (x.shape == self.shape and _np.can_cast(x.dtype, self.dtype)
                and bool(_np.all(x >= self.low)) and bool(_np.all(x <= self.high)))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def box(low, high, shape, dtype=_np.float64):
    """A gymnasium Box where gymnasium is there, else tau4d's Box."""
    if _GymnasiumBox is not None:
        return _GymnasiumBox(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)
