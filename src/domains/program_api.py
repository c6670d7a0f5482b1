# ---------------------------------------------------------------------------------------------
# Names every plan program can use, in every domain.
#
# Your program defines two functions:
#
#   def gen_plan(initial, p1, p2, ...) -> list[Action]
#       `initial` is the initial state (the domain's belief object, see below). The other
#       parameters are numbers or strings (never lists or dicts); their values are chosen by a
#       sampler so that the plan is checked for many different values.
#
#   def gen_domain(initial) -> dict[str, Sampler]
#       One sampler per parameter of gen_plan after `initial`, keyed by the parameter's name.
#
# `np` (numpy) and `math` are already imported. Nothing else can be imported that touches the
# outside world: files, the network, processes and the environment are not available.
# ---------------------------------------------------------------------------------------------
import math

import numpy as np
from _ifl_sandbox import randint as _ifl_randint
from _ifl_sandbox import uniform as _ifl_uniform


class Action:
    """One step of a plan: a skill name and its parameters.

    Action("pick", [x, y, z]) or Action("place", [x, y, z]). `params` is a list (or tuple or
    numpy array) of numbers, strings or pose objects.
    """

    __slots__ = ("name", "params")

    def __init__(self, name="default", params=()):
        self.name = name
        self.params = params

    def __repr__(self):
        return f"Action({self.name!r}, {list(self.params)!r})"


class Sampler:
    """Base class of the samplers gen_domain returns."""

    def sample(self):
        raise NotImplementedError


class ContinuousSampler(Sampler):
    """A real number drawn uniformly from [min, max). Requires min < max."""

    __slots__ = ("min", "max")

    def __init__(self, min=0.0, max=1.0):
        self.min = min
        self.max = max

    def sample(self):
        """A value in [min, max), from the checker's seeded random stream."""
        return _ifl_uniform(float(self.min), float(self.max))

    def _ifl_describe(self):
        return {"kind": "continuous", "min": self.min, "max": self.max}

    def __repr__(self):
        return f"ContinuousSampler({self.min!r}, {self.max!r})"


class DiscreteSampler(Sampler):
    """One of `values` (numbers or strings), each equally likely. Requires a non-empty list."""

    __slots__ = ("values",)

    def __init__(self, values):
        self.values = list(values)

    def sample(self):
        """One of the values, from the checker's seeded random stream."""
        return self.values[_ifl_randint(len(self.values))]

    def _ifl_describe(self):
        return {"kind": "discrete", "values": self.values}

    def __repr__(self):
        return f"DiscreteSampler({self.values!r})"
