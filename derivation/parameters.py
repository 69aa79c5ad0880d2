"""User-facing parameters of both swimmers: defaults, units, validation, and the values of the
derivation's symbols they determine. Plain Python (no SymPy), so numeric work can start fast.

Defaults (the paper's normalisation): total length 1 (three equal links, half-length L = 1/6;
``link_ratio`` λ = ℓ_outer/ℓ_middle ≠ 1 makes the outer links λ times the middle one),
longitudinal drag 1 per unit length (k = 2 in the paper's eq. 3), drag ratio r = 2, aspect
ratio a/b = 10, fluid density 1, link bodies at the fluid density, rotational added mass as
printed in the paper.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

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
    integer: bool = False
    #: inclusive range in which results are representable (evaluation is nondimensional, so A
    #: is exact at any scale; the bound keeps the metric's energy scale and r³, b⁻⁴ finite)
    span: tuple[float, float] = (1e-60, 1e60)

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
        if self.integer and number != int(number):
            raise ParameterError(f"parameter {self.name}={value!r} must be an integer")
        if self.minimum is not None and not number > self.minimum:
            raise ParameterError(f"parameter {self.name}={value!r} must be > {self.minimum:g}")
        lo, hi = self.span
        if not lo <= number <= hi:
            raise ParameterError(
                f"parameter {self.name}={value!r} is outside [{lo:g}, {hi:g}], the range in "
                "which swimgeom's results are representable in double precision"
            )
        return value


PARAMETERS: dict[str, dict[str, Parameter]] = {
    "low_re": {
        p.name: p
        for p in (
            Parameter("length", 1, "m", "total swimmer length", 0),
            Parameter(
                "link_ratio",
                1,
                "1",
                "outer / middle link length ratio λ = ℓ₁/ℓ₂ = ℓ₃/ℓ₂ at fixed total length (every "
                "outer-link dimension is λ times the middle link's)",
                0,
                span=(1e-6, 1e6),
            ),
            Parameter(
                "drag_ratio", 2, "1", "lateral / longitudinal drag ratio r", 0, span=(1e-12, 1e12)
            ),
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
            Parameter(
                "hydrodynamics",
                "paper",
                "",
                "paper: resistive force theory (drag_model), closed form; coupled: 3D Stokes flow "
                "round three prolate spheroids (spectral solver); decoupled: the coupled model's "
                "geometry with isolated-spheroid resistances (Chwang & Wu)",
                choices=("paper", "coupled", "decoupled"),
            ),
            Parameter(
                "aspect_ratio",
                None,
                "1",
                "spheroid semi-axes ratio a/b of hydrodynamics=coupled|decoupled (default 20)",
                1,
                span=(1.5, 1e4),
            ),
            Parameter(
                "viscosity",
                None,
                "Pa s",
                "fluid viscosity μ of hydrodynamics=coupled|decoupled (default 1)",
                0,
            ),
            Parameter(
                "joint_gap",
                None,
                "L",
                "tip-to-tip gap g between neighbouring spheroids in the straight shape, in link "
                "half-lengths L; semi-major axis a = L (1 − g/2) (hydrodynamics=coupled|decoupled; "
                "default 0.1)",
                span=(1e-3, 1.9),
            ),
            Parameter(
                "resolution",
                None,
                "1",
                "harmonic degree per spheroid of the coupled solver (default: chosen per shape "
                "until two resolutions agree to the solver tolerance)",
                integer=True,
                span=(8, 96),
            ),
        )
    },
    "high_re": {
        p.name: p
        for p in (
            Parameter("length", 1, "m", "total swimmer length (three elliptical links)", 0),
            Parameter(
                "link_ratio",
                1,
                "1",
                "outer / middle link length ratio λ = ℓ₁/ℓ₂ = ℓ₃/ℓ₂ at fixed total length (every "
                "outer-link dimension is λ times the middle link's)",
                0,
                span=(1e-6, 1e6),
            ),
            Parameter(
                "aspect_ratio", 10, "1", "link ellipse semi-axes ratio a/b", 1, span=(1, 1e12)
            ),
            Parameter("fluid_density", 1, "kg m^-2", "fluid density ρ (planar)", 0),
            Parameter(
                "body_density", None, "kg m^-2", "link density ρ_b (default: = fluid density)", 0
            ),
            Parameter(
                "added_mass",
                "paper",
                "",
                "rotational added mass of hydrodynamics=paper: paper ρ(a²−b²)², "
                "potential_flow ρπ(a²−b²)²/8, none = floating snake (no added mass at all)",
                choices=("paper", "potential_flow", "none"),
            ),
            Parameter(
                "hydrodynamics",
                "paper",
                "",
                "paper: each link alone, closed form; coupled: 2D potential flow round all three "
                "ellipses (boundary-integral solver); decoupled: the coupled model's geometry "
                "with isolated-ellipse added masses",
                choices=("paper", "coupled", "decoupled"),
            ),
            Parameter(
                "joint_gap",
                None,
                "L",
                "tip-to-tip gap g between neighbouring links in the straight shape, in link "
                "half-lengths L; ellipse semi-major axis a = L (1 − g/2) (default: 0 for "
                "hydrodynamics=paper, 0.1 for coupled and decoupled)",
                span=(0, 1.9),
            ),
            Parameter(
                "resolution",
                None,
                "1",
                "boundary nodes per ellipse of the coupled solver (default: chosen per shape "
                "until two resolutions agree to the solver tolerance)",
                integer=True,
                span=(16, 4096),
            ),
        )
    },
}

#: parameters that change the symbolic derivation itself (the rest are substituted numbers)
STRUCTURAL = {"low_re": ("drag_model",), "high_re": ("added_mass",)}

#: names of each regime's derivation symbols, in a fixed order (also the C struct order)
SYMBOL_NAMES = {
    "low_re": ("L", "lamda", "k", "r"),
    "high_re": ("L", "lamda", "a", "b", "rho", "rho_b", "kappa"),
}
SYMBOL_MEANING = {
    "L": "middle link half-length (= length / (2 (1 + 2 lamda)); length/6 for equal links)",
    "lamda": "outer / middle link length ratio (link_ratio)",
    "k": "drag constant of eq. 3 (longitudinal drag k/2 per unit length)",
    "r": "lateral / longitudinal drag ratio",
    "a": "middle ellipse semi-major axis (= L (1 - joint_gap / 2); = L in the paper)",
    "b": "middle ellipse semi-minor axis (= a / aspect_ratio)",
    "rho": "fluid density",
    "rho_b": "link body density",
    "kappa": "rotational added-mass coefficient (paper: 1, potential flow: pi/8)",
}


#: which symbols each user parameter determines (for substituting only what a user gave)
DETERMINES = {
    "length": ("L", "a", "b"),
    "link_ratio": ("L", "lamda", "a", "b"),
    "drag_ratio": ("r",),
    "drag_coefficient": ("k",),
    "aspect_ratio": ("b",),
    "fluid_density": ("rho", "rho_b"),
    "body_density": ("rho_b",),
    "added_mass": ("kappa",),
    "drag_model": (),
    "hydrodynamics": (),
    "joint_gap": ("a", "b"),
    "resolution": (),
    "viscosity": (),
}

#: the joint gap of each hydrodynamics model when none is given (link half-lengths)
DEFAULT_JOINT_GAP = {"paper": 0.0, "coupled": 0.1, "decoupled": 0.1}
#: low Re: the Stokes models' own parameters (their defaults) and the RFT model's
STOKES_DEFAULTS = {"aspect_ratio": 20, "viscosity": 1, "joint_gap": 0.1}
RFT_ONLY = ("drag_ratio", "drag_coefficient", "drag_model")


#: the integrators' relative tolerance range (Python model and FMU alike): below 1e-13 the
#: error estimate of a double-precision step is rounding noise, at 1e-2 it is no estimate
TOLERANCE_RANGE = (1e-13, 1e-2)


def parse_params(items: list[str]) -> dict[str, str]:
    """NAME=VALUE strings (the CLIs' --param) as a dict of stripped strings; unchecked names."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise ParameterError(f"--param {item!r} must be NAME=VALUE")
        if name.strip() in out:
            raise ParameterError(f"--param {name.strip()} is given twice")
        out[name.strip()] = value.strip()
    return out


def check_tolerance(value: Any, what: str = "tolerance") -> float:
    """A relative integration tolerance in :data:`TOLERANCE_RANGE` (ParameterError if not)."""
    lo, hi = TOLERANCE_RANGE
    try:
        tol = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{what} {value!r} is not a number") from None
    if not lo <= tol < hi:
        raise ParameterError(f"{what} {value!r} must be in [{lo:g}, {hi:g})")
    return tol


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
    if out["hydrodynamics"] != "paper" and float(out["link_ratio"]) != 1:
        raise ParameterError(
            f"parameter link_ratio={out['link_ratio']!r} applies to hydrodynamics=paper only: "
            f"the {out['hydrodynamics']} solvers are built for three equal links"
        )
    if regime == "high_re":
        _check_hydrodynamics(out)
    else:
        _check_stokes(out)
    return out


def _check_stokes(params: dict[str, Any]) -> None:
    """Low Re: fill the Stokes models' defaults; refuse options of the other model."""
    model = params["hydrodynamics"]
    stokes = (*STOKES_DEFAULTS, "resolution")
    if model == "paper":
        given = [name for name in stokes if params[name] is not None]
        if given:
            raise ParameterError(
                f"parameter {given[0]} applies to hydrodynamics=coupled or decoupled only (the "
                "paper's resistive-force model has no link bodies)"
            )
        return
    defaults = PARAMETERS["low_re"]
    changed = [name for name in RFT_ONLY if params[name] != defaults[name].default]
    if changed:
        raise ParameterError(
            f"parameter {changed[0]}={params[changed[0]]!r} applies to hydrodynamics=paper "
            f"only: hydrodynamics={model} takes its drag from Stokes flow round the spheroids "
            "(aspect_ratio, viscosity)"
        )
    if model == "decoupled" and params["resolution"] is not None:
        raise ParameterError(
            "parameter resolution applies to hydrodynamics=coupled only (decoupled is closed "
            "form per link)"
        )
    for name, value in STOKES_DEFAULTS.items():
        if params[name] is None:
            params[name] = value


def _check_hydrodynamics(params: dict[str, Any]) -> None:
    """Fill the joint gap of the hydrodynamics model; refuse options that do not apply to it."""
    model = params["hydrodynamics"]
    if params["joint_gap"] is None:
        params["joint_gap"] = DEFAULT_JOINT_GAP[model]
    if model == "paper":
        if params["resolution"] is not None:
            raise ParameterError(
                "parameter resolution applies to hydrodynamics=coupled only (the paper's model "
                "is closed form)"
            )
        return
    if params["added_mass"] != "paper":
        raise ParameterError(
            f"parameter added_mass={params['added_mass']!r} applies to hydrodynamics=paper "
            f"only: hydrodynamics={model} takes the ellipses' potential-flow added mass"
        )
    if model == "decoupled" and params["resolution"] is not None:
        raise ParameterError(
            "parameter resolution applies to hydrodynamics=coupled only (decoupled is closed "
            "form per link)"
        )


def canonical(regime: str, **values: Any) -> dict[str, Any]:
    """Resolved parameters with numbers as floats: equal dicts mean the same model."""
    resolved = resolve(regime, **values)  # refuses an unknown regime by name
    table = PARAMETERS[regime]
    return {k: (v if table[k].choices or v is None else float(v)) for k, v in resolved.items()}


def structure(regime: str, params: dict[str, Any]) -> dict[str, str]:
    """The symbolic structure the structural options select: what identifies a derivation
    (``paper`` and ``potential_flow`` share one, with κ symbolic)."""

    def of(name: str) -> str:
        value = params[name]
        shared = regime == "high_re" and value in ("paper", "potential_flow")
        return "ideal_fluid" if shared else value

    return {"regime": regime, **{name: of(name) for name in STRUCTURAL[regime]}}


def link_half_lengths(regime: str, params: dict[str, Any]) -> tuple[float, float, float]:
    """Half-lengths of links 1, 2, 3 (tail, middle, head) for parameters (defaults filled)."""
    values = symbol_values(regime, resolve(regime, **params))
    outer = values["lamda"] * values["L"]
    return outer, values["L"], outer


def symbol_values(
    regime: str, params: dict[str, Any], number: Callable = float, pi: Any = math.pi
) -> dict[str, Any]:
    """Values of the derivation's symbols, by name, for resolved parameters.

    ``number`` converts a parameter value and ``pi`` is π in that number type: floats by
    default; :func:`swimgeom.derivation.swimmer.exact` gives exact SymPy values.
    """
    ratio = number(params["link_ratio"])
    half = number(params["length"]) / (2 * (1 + 2 * ratio))
    if regime == "low_re":
        return {
            "L": half,
            "lamda": ratio,
            "k": 2 * number(params["drag_coefficient"]),
            "r": number(params["drag_ratio"]),
        }
    rho = number(params["fluid_density"])
    rho_b = rho if params["body_density"] is None else number(params["body_density"])
    kappa = {"paper": 1, "potential_flow": pi / 8, "none": 0}[params["added_mass"]]
    major = half * (1 - number(params["joint_gap"]) / 2)  # resolve() fills the gap
    return {
        "L": half,
        "lamda": ratio,
        "a": major,
        "b": major / number(params["aspect_ratio"]),
        "rho": rho,
        "rho_b": rho_b,
        "kappa": number(kappa) if isinstance(kappa, int) else kappa,
    }
