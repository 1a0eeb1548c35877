"""compare: GPU values and the paper in, verdicts out — paper values carried with the error GLSL 4.60's precision rules allow, and verdicts.

A paper value is an ``Approx``: the exact result (float64, computed from the
scene's exact float32 inputs) and a bound on how far a conforming GPU's float32
result may lie from it. Every operation adds what the GLSL 4.60 "Range and
Precision" table (§4.7.1, ``SPEC``) lets it add and passes its operands'
errors on, so a budget is never a guessed epsilon. Vector errors are bounds on
the length of the error vector: dot, cross and normalize are measured against
their operands' magnitudes, not per component. Where a comparison, ``max`` or
``fract`` could go either way within the budget, the paper keeps both outcomes
(the ball that holds them) rather than guessing one.
"""

from .approx import FLUSH, SPEC, SUBTEXEL, ULP, Approx, add, div, exact, lift, mul
from .ops import (
    Cond,
    clamp,
    compare,
    cross,
    dot,
    fract,
    inversesqrt,
    length,
    matvec,
    max_,
    min_,
    mix,
    normalize,
    pow_,
    reflect,
    select,
    splat,
    sqrt,
    texture,
    texture_size,
    transpose,
    vec,
)
from .verdict import Verdict, judge, tightest, ulp_distance, ulp_unit

__all__ = ['Approx', 'FLUSH', 'SPEC', 'SUBTEXEL', 'ULP', 'exact', 'lift', 'Cond', 'add', 'clamp', 'compare', 'cross', 'div', 'dot', 'fract', 'inversesqrt', 'length', 'matvec', 'max_', 'min_', 'mix', 'mul', 'normalize', 'pow_', 'reflect', 'select', 'splat', 'sqrt', 'texture', 'texture_size', 'transpose', 'vec', 'Verdict', 'judge', 'tightest', 'ulp_unit', 'ulp_distance']
