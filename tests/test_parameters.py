"""derivation/parameters.py: the defaults, every check and message, which options apply to
which model, and the symbol values parameters determine (no derivation runs here)."""

import dataclasses
import re
from fractions import Fraction
from math import pi

import pytest

from swimgeom.derivation.parameters import (
    PARAMETERS,
    TOLERANCE_RANGE,
    ParameterError,
    canonical,
    check_tolerance,
    link_half_lengths,
    parse_params,
    resolve,
    structure,
    symbol_values,
)


def test_defaults_are_the_papers_normalisation():
    """Length 1 in three equal links, longitudinal drag 1 per unit length (k = 2), r = 2;
    a/b = 10, fluid density 1, bodies at the fluid density, the printed added mass."""
    assert resolve("low_re") == {
        "length": 1,
        "link_ratio": 1,
        "drag_ratio": 2,
        "drag_coefficient": 1,
        "drag_model": "rft",
        "hydrodynamics": "paper",
        **dict.fromkeys(("aspect_ratio", "viscosity", "joint_gap", "resolution")),
    }
    assert resolve("high_re") == {
        "length": 1,
        "link_ratio": 1,
        "aspect_ratio": 10,
        "fluid_density": 1,
        "body_density": None,
        "added_mass": "paper",
        "hydrodynamics": "paper",
        "joint_gap": 0.0,
        "resolution": None,
    }
    assert symbol_values("low_re", resolve("low_re")) == pytest.approx(
        {"L": 1 / 6, "lamda": 1, "k": 2, "r": 2}, rel=1e-15, abs=0
    )
    assert symbol_values("high_re", resolve("high_re")) == pytest.approx(
        {"L": 1 / 6, "lamda": 1, "a": 1 / 6, "b": 1 / 60, "rho": 1, "rho_b": 1, "kappa": 1},
        rel=1e-15,
        abs=0,
    )


def _numeric():
    for regime, table in PARAMETERS.items():
        for p in table.values():
            if not p.choices:
                yield pytest.param(p, id=f"{regime}-{p.name}")


@pytest.mark.parametrize("p", list(_numeric()))
def test_every_number_is_checked_at_its_edges(p):
    """Inclusive span, exclusive minimum, finiteness, integers: each refused by name, and an
    accepted value returned as given."""
    lo, hi = p.span
    span = re.escape(f"[{lo:g}, {hi:g}]")
    above = lo if p.minimum is None or lo > p.minimum else p.minimum + abs(p.minimum) * 1e-9
    for ok in (above, hi, str(hi)):
        assert p.validate(ok) == ok
    outside = (hi + 1, lo - 1) if p.integer else (hi * (1 + 1e-9), lo - max(lo, 1e-300) * 1e-9)
    for bad in outside:
        if p.minimum is None or bad > p.minimum:
            with pytest.raises(ParameterError, match=rf"{p.name}=.* is outside {span}"):
                p.validate(bad)
    if p.minimum is not None:
        with pytest.raises(
            ParameterError, match=rf"{p.name}=.* must be > {re.escape(f'{p.minimum:g}')}$"
        ):
            p.validate(p.minimum)
    for bad, message in [
        ("x", "is not a number"),
        (None, "is not a number"),
        ([1], "not a number"),
    ]:
        with pytest.raises(ParameterError, match=f"parameter {p.name}=.* {message}"):
            p.validate(bad)
    for bad in (float("nan"), float("inf"), "-inf"):
        with pytest.raises(ParameterError, match=f"parameter {p.name}=.* must be finite"):
            p.validate(bad)
    if p.integer:
        assert p.validate(float(lo)) == lo
        with pytest.raises(ParameterError, match=f"{p.name}=.* must be an integer"):
            p.validate(lo + 0.5)


@pytest.mark.parametrize(
    "regime, name, accepted, refused",
    [
        ("high_re", "aspect_ratio", (1.0001, 1e6), (1, 0.5)),  # an ellipse, not a circle
        ("low_re", "aspect_ratio", (1.5, 1e4), (1.49, 1e4 + 1)),  # the Stokes solver's span
        ("high_re", "joint_gap", (0, 1.9), (-0.01, 1.91)),  # links may touch, not overlap
        ("low_re", "joint_gap", (1e-3, 1.9), (0, 1.91)),  # spheroids never touch
        ("low_re", "resolution", (8, 96), (7, 97, 8.5)),
        ("high_re", "resolution", (16, 4096), (15, 4097, 16.5)),
    ],
)
def test_the_physical_bounds(regime, name, accepted, refused):
    p = PARAMETERS[regime][name]
    for value in accepted:
        assert p.validate(value) == value
    for value in refused:
        with pytest.raises(ParameterError, match=name):
            p.validate(value)


def test_the_table_is_read_only():
    with pytest.raises(dataclasses.FrozenInstanceError):
        PARAMETERS["low_re"]["length"].default = 2


@pytest.mark.parametrize(
    "regime, name, bound, typical",
    [
        ("low_re", "length", 0, (1e-3, 1e3)),
        ("low_re", "link_ratio", 0, (1e-6, 0.2, 5, 1e6)),
        ("low_re", "drag_ratio", 0, (1e-12, 1.2, 6, 1e12)),
        ("low_re", "drag_coefficient", 0, (0.3, 3)),
        ("low_re", "viscosity", 0, (1e-3, 1e3)),
        ("low_re", "aspect_ratio", 1, (20,)),  # its span starts at 1.5: the schema states 1
        ("high_re", "length", 0, (1e-3, 1e3)),
        ("high_re", "link_ratio", 0, (1e-6, 0.2, 5, 1e6)),
        ("high_re", "aspect_ratio", 1, (10,)),
        ("high_re", "fluid_density", 0, (0.3, 3)),
        ("high_re", "body_density", 0, (0.3, 3)),
    ],
)
def test_positive_quantities_say_so(regime, name, bound, typical):
    """The bound the message, the config schema's exclusiveMinimum and the FMU's min state;
    values across the useful range pass it."""
    for value in typical:
        assert PARAMETERS[regime][name].validate(value) == value
    for value in (bound, bound - 1):
        with pytest.raises(ParameterError, match=rf"{name}={value!r} must be > {bound}$"):
            PARAMETERS[regime][name].validate(value)


def test_choices_are_named_in_the_message():
    p = PARAMETERS["high_re"]["added_mass"]
    assert p.validate("none") == "none"
    with pytest.raises(ParameterError, match=r"added_mass='huge' is not one of paper, potential"):
        p.validate("huge")


def test_params_from_the_command_line():
    assert parse_params([" a = 1 ", "b=x=y", "c="]) == {"a": "1", "b": "x=y", "c": ""}
    assert parse_params([]) == {}
    for bad, message in [
        (["a"], "'a' must be NAME=VALUE"),
        (["=1"], "'=1' must be NAME=VALUE"),
        (["a=1", " a=2"], "a is given twice"),
    ]:
        with pytest.raises(ParameterError, match=message):
            parse_params(bad)


def test_unknown_names_and_regimes_are_refused():
    with pytest.raises(ParameterError, match="unknown regime 'mid_re': expected one of low_re"):
        resolve("mid_re")
    with pytest.raises(ParameterError, match=r"unknown low_re parameter 'aa': expected one of len"):
        resolve("low_re", zz=1, aa=2)
    with pytest.raises(ParameterError, match="unknown high_re parameter 'drag_ratio'"):
        resolve("high_re", drag_ratio=2)


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_link_ratio_needs_the_papers_model(regime):
    for model in ("coupled", "decoupled"):
        with pytest.raises(ParameterError, match=rf"link_ratio=0.5 applies to .*the {model}"):
            resolve(regime, hydrodynamics=model, link_ratio=0.5)
        assert resolve(regime, hydrodynamics=model, link_ratio="1.0")["link_ratio"] == "1.0"
    assert resolve(regime, link_ratio=0.5)["link_ratio"] == 0.5


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_only_equal_links_for_the_solvers(regime):
    for ratio in (0.5, 2):
        with pytest.raises(ParameterError, match=f"link_ratio={ratio} applies to"):
            resolve(regime, hydrodynamics="coupled", link_ratio=ratio)


def test_the_first_refused_drag_option_is_named():
    with pytest.raises(ParameterError, match=r"drag_ratio=3 applies to hydrodynamics=paper"):
        resolve("low_re", hydrodynamics="coupled", drag_coefficient=2, drag_ratio=3)


def test_low_re_options_apply_to_their_model():
    """The paper's RFT model refuses the Stokes models' options; those refuse RFT's; the
    Stokes models fill their defaults and keep what is given."""
    for name, value in [("aspect_ratio", 20), ("viscosity", 1), ("joint_gap", 0.1)]:
        with pytest.raises(ParameterError, match=f"{name} applies to hydrodynamics=coupled or"):
            resolve("low_re", **{name: value})
    with pytest.raises(ParameterError, match="resolution applies to hydrodynamics=coupled or"):
        resolve("low_re", resolution=16)
    with pytest.raises(ParameterError, match="parameter aspect_ratio applies"):
        resolve("low_re", viscosity=2, aspect_ratio=8)  # the first in the table
    for model in ("coupled", "decoupled"):
        got = resolve("low_re", hydrodynamics=model)
        assert (got["aspect_ratio"], got["viscosity"], got["joint_gap"]) == (20, 1, 0.1)
        got = resolve("low_re", hydrodynamics=model, aspect_ratio=8, viscosity=2, joint_gap=0.5)
        assert (got["aspect_ratio"], got["viscosity"], got["joint_gap"]) == (8, 2, 0.5)
        assert resolve("low_re", hydrodynamics=model, drag_ratio=2)["drag_ratio"] == 2
        for name, value in [
            ("drag_ratio", 3),
            ("drag_coefficient", 2),
            ("drag_model", "kinematic_snake"),
        ]:
            with pytest.raises(
                ParameterError,
                match=rf"{name}={value!r} applies to hydrodynamics=paper only: "
                rf"hydrodynamics={model} takes",
            ):
                resolve("low_re", hydrodynamics=model, **{name: value})
    assert resolve("low_re", hydrodynamics="coupled", resolution=16)["resolution"] == 16
    with pytest.raises(ParameterError, match="resolution applies to hydrodynamics=coupled only"):
        resolve("low_re", hydrodynamics="decoupled", resolution=16)


def test_high_re_options_apply_to_their_model():
    assert resolve("high_re", joint_gap=0.3)["joint_gap"] == 0.3
    for model in ("coupled", "decoupled"):
        assert resolve("high_re", hydrodynamics=model)["joint_gap"] == 0.1
        assert resolve("high_re", hydrodynamics=model, joint_gap=0)["joint_gap"] == 0
        for added in ("potential_flow", "none"):
            with pytest.raises(
                ParameterError, match=rf"added_mass='{added}' applies to .*hydrodynamics={model}"
            ):
                resolve("high_re", hydrodynamics=model, added_mass=added)
    with pytest.raises(ParameterError, match="resolution applies to .*the paper's model"):
        resolve("high_re", resolution=64)
    assert resolve("high_re", hydrodynamics="coupled", resolution=64)["resolution"] == 64
    with pytest.raises(ParameterError, match="resolution applies to .*decoupled is closed"):
        resolve("high_re", hydrodynamics="decoupled", resolution=64)


def test_canonical_parameters_compare_as_models():
    low = canonical("low_re", length="2", drag_ratio=3)
    assert low == canonical("low_re", length=2.0, drag_ratio="3.0")
    assert low["length"] == 2.0 and type(low["length"]) is float
    assert low["drag_model"] == "rft" and low["aspect_ratio"] is None
    assert canonical("high_re")["joint_gap"] == 0.0
    with pytest.raises(ParameterError, match="unknown regime"):
        canonical("mid_re")


def test_structure_names_the_derivation():
    assert structure("low_re", resolve("low_re")) == {"regime": "low_re", "drag_model": "rft"}
    snake = resolve("low_re", drag_model="kinematic_snake")
    assert structure("low_re", snake)["drag_model"] == "kinematic_snake"
    for added, name in [("paper", "ideal_fluid"), ("potential_flow", "ideal_fluid")]:
        params = resolve("high_re", added_mass=added)
        assert structure("high_re", params) == {"regime": "high_re", "added_mass": name}
    assert structure("high_re", resolve("high_re", added_mass="none"))["added_mass"] == "none"


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_link_lengths_add_up_to_the_swimmer(regime):
    assert link_half_lengths(regime, {}) == pytest.approx((1 / 6,) * 3, rel=1e-15, abs=0)
    outer, middle, outer_again = link_half_lengths(regime, {"link_ratio": 3, "length": 3})
    assert (outer, middle) == pytest.approx((9 / 14, 3 / 14), rel=1e-15, abs=0)
    assert outer_again == outer
    assert 2 * (outer + middle + outer_again) == pytest.approx(3, rel=1e-15, abs=0)


def test_high_re_symbols():
    """ρ_b follows ρ unless given; κ per added-mass choice; the gap shortens a, b = a/(a/b)."""
    v = symbol_values("high_re", resolve("high_re", fluid_density=2))
    assert (v["rho"], v["rho_b"]) == (2, 2)
    v = symbol_values("high_re", resolve("high_re", fluid_density=2, body_density=3))
    assert (v["rho"], v["rho_b"]) == (2, 3)
    kappas = {"paper": 1, "potential_flow": pi / 8, "none": 0}
    for added, kappa in kappas.items():
        assert symbol_values("high_re", resolve("high_re", added_mass=added))["kappa"] == kappa
    v = symbol_values("high_re", resolve("high_re", hydrodynamics="coupled", aspect_ratio=4))
    assert (v["a"], v["b"]) == pytest.approx((0.95 / 6, 0.95 / 24), rel=1e-15, abs=0)
    v = symbol_values("low_re", resolve("low_re", drag_coefficient=3, drag_ratio=5))
    assert (v["k"], v["r"]) == (6, 5)


def test_symbol_values_in_another_number_type():
    """Exact values (as `swimmer.exact` gets them): every symbol in the given type, π given."""
    third = Fraction(355, 113)
    for added, kappa in [("paper", Fraction(1)), ("potential_flow", third / 8), ("none", 0)]:
        params = resolve("high_re", added_mass=added, aspect_ratio=4, joint_gap=0.5)
        v = symbol_values("high_re", params, number=Fraction, pi=third)
        assert v == {
            "L": Fraction(1, 6),
            "lamda": 1,
            "a": Fraction(1, 8),
            "b": Fraction(1, 32),
            "rho": 1,
            "rho_b": 1,
            "kappa": kappa,
        }
        assert all(type(x) is Fraction for x in v.values()), v
    v = symbol_values("low_re", resolve("low_re", length=2), number=Fraction)
    assert v == {"L": Fraction(1, 3), "lamda": 1, "k": 2, "r": 2}
    assert all(type(x) is Fraction for x in v.values())


def test_names_read_at_run_time_are_compared_by_value():
    """A regime or choice parsed from a command line or config is equal to the literal, not
    the same object."""

    def fresh(text):
        return "".join(list(text))

    literal = "low_re"
    assert fresh(literal) == literal and fresh(literal) is not literal
    with pytest.raises(ParameterError, match="resolution applies to .*decoupled is closed"):
        resolve("low_re", hydrodynamics=fresh("decoupled"), resolution=16)
    with pytest.raises(ParameterError, match="resolution applies to .*decoupled is closed"):
        resolve("high_re", hydrodynamics=fresh("decoupled"), resolution=64)
    coupled = resolve("high_re", hydrodynamics="coupled", added_mass=fresh("paper"))
    assert coupled["added_mass"] == "paper"
    assert resolve("high_re", hydrodynamics=fresh("paper"), link_ratio=2)["link_ratio"] == 2
    with pytest.raises(ParameterError, match="resolution applies to .*the paper's model"):
        resolve("high_re", hydrodynamics=fresh("paper"), resolution=64)
    with pytest.raises(ParameterError, match="aspect_ratio applies to hydrodynamics=coupled or"):
        resolve("low_re", hydrodynamics=fresh("paper"), aspect_ratio=8)
    stokes = resolve("low_re", hydrodynamics="coupled", drag_model=fresh("rft"), drag_ratio=2.0)
    assert (stokes["drag_model"], stokes["drag_ratio"]) == ("rft", 2.0)  # the defaults, equal
    assert symbol_values(fresh("low_re"), resolve("low_re"))["k"] == 2
    assert structure(fresh("high_re"), resolve("high_re")) == {
        "regime": "high_re",
        "added_mass": "ideal_fluid",
    }


def test_tolerances_are_checked_by_name():
    assert check_tolerance("1e-13") == 1e-13 and check_tolerance(5e-3, "sweep tol") == 5e-3
    assert check_tolerance(TOLERANCE_RANGE[0]) == TOLERANCE_RANGE[0]  # inclusive below
    for bad in ("tight", None, [1e-8]):
        with pytest.raises(ParameterError, match=r"sweep tol .* is not a number"):
            check_tolerance(bad, "sweep tol")
    for bad in (1e-14, 1e-2, 0.5, float("nan"), -1.0):  # below, at and above the range
        with pytest.raises(ParameterError, match=r"tolerance .* must be in \[1e-13, 0.01\)"):
            check_tolerance(bad)
