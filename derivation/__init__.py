"""Symbolic derivation of the three-link swimmer's local connection (stage 1 of the pipeline).

>>> from swimgeom.derivation import derive
>>> d = derive("low_re")  # closed-form A(r), ξ = −A ṙ, cached on disk
>>> d.local_connection.shape  # sympy Matrix (rows x, y, θ; columns α1, α2)
(3, 2)
>>> d.numeric(drag_ratio=3).connection(0.3, -0.2).round(6)
array([[ 0.023708,  0.021321],
       [ 0.052869,  0.052848],
       [-0.260014,  0.263514]])
>>> from swimgeom.derivation.numeric import numeric_swimmer  # the same, without SymPy
>>> numeric_swimmer("low_re", drag_ratio=3).connection(0.3, -0.2).round(6)[2]
array([-0.260014,  0.263514])
"""

from .parameters import PARAMETERS, REGIMES, ParameterError

_SYMBOLIC = ("ALPHA", "COLUMNS", "ROWS", "SwimmerDerivation", "derive")


def __getattr__(name: str):
    """The symbolic API on first use, so numeric work (``.numeric``) never imports SymPy."""
    if name in _SYMBOLIC:
        from . import swimmer

        return getattr(swimmer, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "ALPHA",
    "COLUMNS",
    "PARAMETERS",
    "REGIMES",
    "ROWS",
    "ParameterError",
    "SwimmerDerivation",
    "derive",
]
