"""User-facing parameters of both swimmers: defaults, units, validation, and their symbols.

Defaults (the paper's normalisation): total length 1 (three equal links, half-length L = 1/6),
longitudinal drag 1 per unit length (k = 2 in the paper's eq. 3), drag ratio r = 2, aspect
ratio a/b = 10, fluid density 1, link bodies at the fluid density, rotational added mass as
printed in the paper.
"""

import math
from dataclasses import dataclass
from typing import Any

import sympy as sp

REGIMES = ("low_re", "high_re")


class ParameterError(ValueError):
    """A parameter name or value is invalid; the message names it and what is allowed."""


@dataclass(frozen=True)
class Parameter:
    name: str
    default: Any
    unit: str
    description: str
    minimum: float | None = None  # exclusive lower bound for numbers
    choices: tuple[str, ...] = ()

    def validate(self, value: Any) -> Any:
        if self.choices:
            if value not in self.choices:
                raise ParameterError(
                    f"parameter {self.name}={value!r} is not one of {', '.join(self.choices)}"
                )
            return value
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"parameter {self.name}={value!r} is not a number") from None
        if not math.isfinite(number):
            raise ParameterError(f"parameter {self.name}={value!r} must be finite")
        if self.minimum is not None and not number > self.minimum:
            raise ParameterError(f"parameter {self.name}={value!r} must be > {self.minimum:g}")
        return value


PARAMETERS: dict[str, dict[str, Parameter]] = {
    "low_re": {
        p.name: p
        for p in (
            Parameter("length", 1, "m", "total swimmer length (three equal links)", 0),
            Parameter("drag_ratio", 2, "1", "lateral / longitudinal drag ratio r", 0),
            Parameter(
                "drag_coefficient", 1, "N s m^-2", "longitudinal drag per unit length, k/2", 0
            ),
            Parameter(
                "drag_model",
                "rft",
                "",
                "rft: resistive force theory; kinematic_snake: r → ∞ and no rotational drag",
                choices=("rft", "kinematic_snake"),
            ),
        )
    },
    "high_re": {
        p.name: p
        for p in (
            Parameter("length", 1, "m", "total swimmer length (three equal elliptical links)", 0),
            Parameter("aspect_ratio", 10, "1", "link ellipse semi-axes ratio a/b", 1),
            Parameter("fluid_density", 1, "kg m^-2", "fluid density ρ (planar)", 0),
            Parameter(
                "body_density", None, "kg m^-2", "link density ρ_b (default: = fluid density)", 0
            ),
            Parameter(
                "added_mass",
                "paper",
                "",
                "rotational added mass: paper ρ(a²−b²)², potential_flow ρπ(a²−b²)²/8, "
                "none = floating snake (no added mass at all)",
                choices=("paper", "potential_flow", "none"),
            ),
        )
    },
}

#: parameters that change the symbolic derivation itself (the rest are substituted numbers)
STRUCTURAL = {"low_re": ("drag_model",), "high_re": ("added_mass",)}

#: symbols of each regime's derivation, in a fixed order (this order is also the C struct order)
SYMBOLS: dict[str, dict[str, sp.Symbol]] = {
    "low_re": {n: sp.Symbol(n, positive=True) for n in ("L", "k", "r")},
    "high_re": {n: sp.Symbol(n, positive=True) for n in ("L", "b", "rho", "rho_b", "kappa")},
}
SYMBOL_MEANING = {
    "L": "link half-length (= length/6)",
    "k": "drag constant of eq. 3 (longitudinal drag k/2 per unit length)",
    "r": "lateral / longitudinal drag ratio",
    "b": "ellipse semi-minor axis (= L / aspect_ratio)",
    "rho": "fluid density",
    "rho_b": "link body density",
    "kappa": "rotational added-mass coefficient (paper: 1, potential flow: pi/8)",
}


#: which symbols each user parameter determines (for substituting only what a user gave)
DETERMINES = {
    "length": ("L", "b"),
    "drag_ratio": ("r",),
    "drag_coefficient": ("k",),
    "aspect_ratio": ("b",),
    "fluid_density": ("rho", "rho_b"),
    "body_density": ("rho_b",),
    "added_mass": ("kappa",),
    "drag_model": (),
}


def check_regime(regime: str) -> str:
    if regime not in REGIMES:
        raise ParameterError(f"unknown regime {regime!r}: expected one of {', '.join(REGIMES)}")
    return regime


def resolve(regime: str, **values: Any) -> dict[str, Any]:
    """All parameters of a regime: defaults overridden by ``values``, each validated."""
    table = PARAMETERS[check_regime(regime)]
    unknown = sorted(set(values) - set(table))
    if unknown:
        raise ParameterError(
            f"unknown {regime} parameter {unknown[0]!r}: expected one of {', '.join(table)}"
        )
    out = {name: p.default for name, p in table.items()}
    out.update(values)
    for name, p in table.items():
        if out[name] is not None:
            out[name] = p.validate(out[name])
    return out


def canonical(regime: str, **values: Any) -> dict[str, Any]:
    """Resolved parameters with numbers as floats: equal dicts mean the same model."""
    table = PARAMETERS[regime]
    return {
        k: (v if table[k].choices or v is None else float(v))
        for k, v in resolve(regime, **values).items()
    }


def exact(value: Any) -> sp.Expr:
    """A number as an exact sympy value ('0.1' → 1/10; floats by their shortest repr)."""
    return sp.Rational(str(value)) if not isinstance(value, sp.Basic) else value


def symbol_values(regime: str, params: dict[str, Any]) -> dict[sp.Symbol, sp.Expr]:
    """Exact values of the derivation's symbols for resolved parameters."""
    s = SYMBOLS[regime]
    half = exact(params["length"]) / 6
    if regime == "low_re":
        return {
            s["L"]: half,
            s["k"]: 2 * exact(params["drag_coefficient"]),
            s["r"]: exact(params["drag_ratio"]),
        }
    rho = exact(params["fluid_density"])
    rho_b = rho if params["body_density"] is None else exact(params["body_density"])
    kappa = {"paper": sp.Integer(1), "potential_flow": sp.pi / 8, "none": sp.Integer(0)}[
        params["added_mass"]
    ]
    return {
        s["L"]: half,
        s["b"]: half / exact(params["aspect_ratio"]),
        s["rho"]: rho,
        s["rho_b"]: rho_b,
        s["kappa"]: kappa,
    }
