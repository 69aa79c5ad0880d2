"""The three-link swimmer at low and high Reynolds number: from link tensors to A(r).

``derive(regime, **options)`` returns a :class:`SwimmerDerivation` holding the symbolic link
Jacobians, link tensors, the local connection A (3×2: rows x, y, θ; columns α1, α2; ξ = −A ṙ)
and the reduced shape metric M, in closed form. Derivations are cached on disk (see
:mod:`.cache`); numeric parameters are substituted afterwards by :meth:`SwimmerDerivation.numeric`.
"""

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import sympy as sp

from . import cache, kinematics, serial, tensors
from .connection import ClosedForm, assemble, connection_and_metric
from .parameters import (
    PARAMETERS,
    STRUCTURAL,
    SYMBOL_NAMES,
    ParameterError,
    resolve,
    structure,
    symbol_values,
)

ALPHA = (sp.Symbol("alpha1", real=True), sp.Symbol("alpha2", real=True))
ROWS = ("x", "y", "theta")
COLUMNS = ("alpha1", "alpha2")
#: the derivation's parameter symbols by regime and name (see parameters.SYMBOL_MEANING)
SYMBOLS: dict[str, dict[str, sp.Symbol]] = {
    regime: {n: sp.Symbol(n, positive=True) for n in names}
    for regime, names in SYMBOL_NAMES.items()
}


def exact(value: Any) -> sp.Expr:
    """A number as an exact sympy value ('0.1' → 1/10; floats by their shortest repr)."""
    return sp.Rational(str(value)) if not isinstance(value, sp.Basic) else value


def three_link_chain() -> tuple[list[sp.Matrix], list[sp.Matrix]]:
    """Link poses (x, y, θ in the middle-link frame) and body-velocity Jacobians of a middle
    link of half-length L between outer links of half-length λL."""
    L, lam = SYMBOLS["low_re"]["L"], SYMBOLS["low_re"]["lamda"]
    poses = kinematics.link_poses([lam * L, L, lam * L], list(ALPHA), base=1)
    angles = kinematics.link_angles(list(ALPHA), base=1)
    xyt = [sp.Matrix([p[0, 2], p[1, 2], a]) for p, a in zip(poses, angles, strict=True)]
    return [x.applyfunc(sp.simplify) for x in xyt], [
        kinematics.link_jacobian(p, ALPHA) for p in poses
    ]


def link_tensors(regime: str, variant: dict[str, str]) -> list[sp.Matrix]:
    """The per-link tensor of each link (tail, middle, head) for a regime and its structural
    variant; every dimension of an outer link is λ times the middle link's."""
    s = SYMBOLS[regime]

    def tensor(scale) -> sp.Matrix:
        if regime == "low_re":
            if variant["drag_model"] == "kinematic_snake":
                return tensors.kinematic_snake_constraint(scale * s["L"], s["k"])
            return tensors.rft_drag(scale * s["L"], s["k"], s["r"])
        a, b = scale * s["a"], scale * s["b"]
        t = tensors.ellipse_body_inertia(a, b, s["rho_b"])
        if variant["added_mass"] != "none":
            t = t + tensors.ellipse_added_mass(a, b, s["rho"], s["kappa"])
        return t

    outer = tensor(s["lamda"])
    return [outer, tensor(1), outer]


@dataclass(frozen=True)
class SwimmerDerivation:
    """Closed-form geometry of one swimmer variant (read-only; build with :func:`derive`)."""

    regime: str
    variant: dict[str, str]
    link_poses: tuple[sp.Matrix, ...]  # (x, y, θ) of each link centre in the middle-link frame
    link_jacobians: tuple[sp.Matrix, ...]
    link_tensors: tuple[sp.Matrix, ...]
    closed_form: ClosedForm
    defaults: dict[str, Any]  # numeric parameters given to derive(); numeric() starts from them

    shape = ALPHA

    @property
    def cache_inputs(self) -> dict[str, str]:
        """What identifies this derivation in the disk cache (with the source fingerprint)."""
        return structure(self.regime, self.variant)

    @property
    def symbols(self) -> dict[str, sp.Symbol]:
        """Parameter symbols of this regime, by name (see parameters.SYMBOL_MEANING)."""
        return dict(SYMBOLS[self.regime])

    @property
    def free_parameters(self) -> tuple[sp.Symbol, ...]:
        """Parameter symbols that actually appear in A or M, in the regime's fixed order."""
        used = set().union(*(e.free_symbols for e in self.closed_form.pieces()))
        return tuple(s for s in SYMBOLS[self.regime].values() if s in used)

    @cached_property
    def local_connection(self) -> sp.Matrix:
        """A(r) as a sympy Matrix (3×2), ξ = −A ṙ."""
        return self.closed_form.connection / self.closed_form.denominator

    @cached_property
    def metric(self) -> sp.Matrix:
        """Reduced shape metric M(r) (2×2): dissipated power (low Re) or 2·KE (high Re) = ṙᵀMṙ."""
        return self.closed_form.metric / self.closed_form.denominator

    @cached_property
    def omega(self) -> sp.Matrix:
        """Ω = Σ JᵢᵀTᵢJᵢ, the (3+2)×(3+2) drag or mass matrix."""
        return assemble(self.link_jacobians, self.link_tensors)

    def parameter_values(self, **params: Any) -> dict[sp.Symbol, sp.Expr]:
        """Exact symbol values for user parameters (defaults filled in, validated)."""
        given = self._parameters(**params)
        values = symbol_values(self.regime, given, number=exact, pi=sp.pi)
        return {SYMBOLS[self.regime][n]: v for n, v in values.items()}

    def _parameters(self, **params: Any) -> dict[str, Any]:
        """Resolved parameters: the defaults given to derive() overridden by ``params``."""
        given = resolve(self.regime, **{**self.variant, **self.defaults, **params})
        if structure(self.regime, given) != self.cache_inputs:
            name = next(n for n in STRUCTURAL[self.regime] if n in params)
            raise ParameterError(
                f"parameter {name}={params[name]!r} needs its own derivation: "
                f"derive({self.regime!r}, {name}={params[name]!r})"
            )
        return given

    def numeric(self, **params: Any):
        """Vectorised numpy evaluators with parameters substituted (see :mod:`.numeric`)."""
        from .numeric import numeric_swimmer

        return numeric_swimmer(self.regime, **self._parameters(**params))


def derive(regime: str, **options: Any) -> SwimmerDerivation:
    """Derive (or load from cache) the closed-form connection of a regime.

    ``options`` are any parameters of the regime (see parameters.PARAMETERS); structural ones
    select the derivation, numeric ones become the defaults of :meth:`SwimmerDerivation.numeric`.
    """
    params = resolve(regime, **options)
    variant = {name: params[name] for name in STRUCTURAL[regime]}
    inputs = structure(regime, variant)

    def compute():
        poses, jac = three_link_chain()
        ten = link_tensors(regime, variant)
        form = connection_and_metric(assemble(jac, ten), ALPHA, list(SYMBOLS[regime].values()))
        return tuple(poses), tuple(jac), tuple(ten), form

    poses, jac, ten, form = cache.memoize(
        "-".join(inputs.values()), inputs, compute, _encode, _decode
    )
    numeric_defaults = {k: v for k, v in options.items() if k not in STRUCTURAL[regime]}
    return SwimmerDerivation(regime, variant, poses, jac, ten, form, numeric_defaults)


def _encode(parts) -> dict:
    poses, jac, ten, form = parts
    return {
        "link_poses": [serial.encode(m) for m in poses],
        "link_jacobians": [serial.encode(m) for m in jac],
        "link_tensors": [serial.encode(m) for m in ten],
        "closed_form": [serial.encode(e) for e in form.pieces()],
    }


def _decode(payload: dict):
    """The cached derivation's parts, checked for their shapes (serial.DecodeError if not)."""

    def matrices(field: str, shape: tuple[int, int]) -> tuple[sp.Matrix, ...]:
        items = tuple(serial.decode(t) for t in payload[field])
        if len(items) != 3 or any(
            not isinstance(m, sp.MatrixBase) or m.shape != shape for m in items
        ):
            raise serial.DecodeError(f"{field}: expected three {shape[0]}×{shape[1]} matrices")
        return items

    pieces = [serial.decode(t) for t in payload["closed_form"]]
    per = 1 + 6 + 4  # D, N_A (3×2), N_M (2×2)
    if len(pieces) != 3 * per or any(isinstance(e, sp.MatrixBase) for e in pieces):
        raise serial.DecodeError("closed_form: expected 33 expressions")

    def form(block: list) -> tuple:
        return block[0], sp.Matrix(3, 2, block[1:7]), sp.Matrix(2, 2, block[7:11])

    blocks = [form(pieces[i * per : (i + 1) * per]) for i in range(3)]
    closed = ClosedForm(*blocks[0], tuple(blocks[1:]))
    return (
        matrices("link_poses", (3, 1)),
        matrices("link_jacobians", (3, 5)),
        matrices("link_tensors", (3, 3)),
        closed,
    )


def entry_index(text: str) -> tuple[int, int]:
    """Parse 'ROW,COL' (0-based numbers or names: x|y|theta, alpha1|alpha2)."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2:
        raise ParameterError(f"entry {text!r} must be ROW,COL (e.g. 2,0 or theta,alpha1)")

    def pick(p: str, names: Sequence[str], what: str) -> int:
        if p in names:
            return names.index(p)
        if p.isdigit() and int(p) < len(names):
            return int(p)
        raise ParameterError(
            f"entry {what} {p!r} must be 0..{len(names) - 1} or one of {', '.join(names)}"
        )

    return pick(parts[0], ROWS, "row"), pick(parts[1], COLUMNS, "column")


__all__ = ["ALPHA", "COLUMNS", "PARAMETERS", "ROWS", "SwimmerDerivation", "derive", "entry_index"]
