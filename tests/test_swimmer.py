"""derivation/swimmer.py without a derivation: exact numbers, the three-link chain against
numeric kinematics, the link tensors of every variant, the derivation record's properties on a
hand-made closed form, what derive() asks the cache for, the cache entry's reader, and entry
names. The derivations themselves are checked in test_derivation and test_closed_form."""

import dataclasses
import json

import numpy as np
import pytest
import sympy as sp
from conftest import link_centres, se2_matrix, twist_matrix
from scipy.linalg import expm

from swimgeom.derivation import serial, swimmer
from swimgeom.derivation.connection import ClosedForm
from swimgeom.derivation.parameters import ParameterError
from swimgeom.derivation.swimmer import ALPHA, SYMBOLS, SwimmerDerivation, entry_index, exact

A1, A2 = ALPHA
LOW, HIGH = SYMBOLS["low_re"], SYMBOLS["high_re"]


def test_symbols_carry_their_assumptions():
    """Joint angles are real and parameters positive: SymPy's simplification relies on it
    (√(L²) = L, no conjugates), and the cache stores the assumptions with each symbol."""
    assert all(a.is_real for a in ALPHA) and [a.name for a in ALPHA] == ["alpha1", "alpha2"]
    for regime, symbols in SYMBOLS.items():
        assert all(s.is_positive for s in symbols.values()), regime
        assert all(s.name == n for n, s in symbols.items()), regime
    assert sp.sqrt(LOW["L"] ** 2) == LOW["L"] and sp.conjugate(A1) == A1


def test_exact_numbers():
    """Decimal strings and floats by their shortest repr become exact rationals; SymPy values
    pass through unchanged."""
    assert exact("0.1") == exact(0.1) == sp.Rational(1, 10)
    assert exact(1e-20) == sp.Rational(1, 10**20)
    assert exact(2) == 2 and isinstance(exact(2), sp.Integer)
    assert exact(sp.pi) is sp.pi
    third = sp.Rational(1, 3)
    assert exact(third) is third


def _world(t, i, L, lam, shape, rdot, twist):
    """Link i's world pose at time t: the body moving with twist, the joints with rdot."""
    centre = link_centres(shape[0] + t * rdot[0], shape[1] + t * rdot[1], L, lam)[i]
    return expm(t * twist) @ se2_matrix(*centre)


def test_three_link_chain_against_numeric_kinematics():
    """Link centres by hand (conftest.link_centres), and each link's body velocity for a body
    twist ξ and joint rates ṙ, by central differences of its world pose exp(tξ) g_i(r + tṙ)."""
    poses, jacobians = swimmer.three_link_chain()
    assert len(poses) == len(jacobians) == 3
    rng = np.random.default_rng(3)
    L, lam, h = 0.17, 1.6, 1e-6
    for _ in range(2):
        a1, a2 = rng.uniform(-1.4, 1.4, 2)
        at = {A1: a1, A2: a2, LOW["L"]: L, LOW["lamda"]: lam}
        xi, rdot = rng.normal(size=3), rng.normal(size=2)
        twist = twist_matrix(xi)

        for i, (pose, jac) in enumerate(zip(poses, jacobians, strict=True)):
            assert pose.shape == (3, 1) and jac.shape == (3, 5)
            got = np.array(pose.evalf(subs=at), float).ravel()
            np.testing.assert_allclose(got, link_centres(a1, a2, L, lam)[i], atol=1e-14)
            g = [_world(t, i, L, lam, (a1, a2), rdot, twist) for t in (0.0, h, -h)]
            body = np.linalg.inv(g[0]) @ (g[1] - g[2]) / (2 * h)
            got = np.array(jac.evalf(subs=at), float) @ np.concatenate([xi, rdot])
            np.testing.assert_allclose(got, [body[0, 2], body[1, 2], body[1, 0]], atol=1e-8)


def test_link_tensors_of_every_variant():
    """Outer links are λ times the middle one in every dimension: drag ∝ length (moment ∝
    length³), mass ∝ area (moment of inertia ∝ area × length²); tail and head are alike."""
    L, lam, k, r = LOW["L"], LOW["lamda"], LOW["k"], LOW["r"]

    def rft(s):
        return sp.diag(k * s * L, r * k * s * L, r * k * (s * L) ** 3 / 3)

    def snake(s):
        return sp.diag(0, k * s * L, 0)

    a, b, rho, rho_b, kappa = (HIGH[n] for n in ("a", "b", "rho", "rho_b", "kappa"))

    def body(s):
        m = rho_b * sp.pi * s**2 * a * b
        return sp.diag(m, m, m * s**2 * (a**2 + b**2) / 4)

    def added(s):
        return sp.diag(
            rho * sp.pi * (s * b) ** 2,
            rho * sp.pi * (s * a) ** 2,
            kappa * rho * s**4 * (a**2 - b**2) ** 2,
        )

    def run_time(name):  # names read at run time (a CLI argument) are compared by value
        return "".join(list(name))

    cases = [
        (run_time("low_re"), {"drag_model": "rft"}, rft),
        ("low_re", {"drag_model": run_time("kinematic_snake")}, snake),
        ("high_re", {"added_mass": "paper"}, lambda s: body(s) + added(s)),
        ("high_re", {"added_mass": "potential_flow"}, lambda s: body(s) + added(s)),
        ("high_re", {"added_mass": run_time("none")}, body),
    ]
    for regime, variant, want in cases:
        got = swimmer.link_tensors(regime, variant)
        assert len(got) == 3, variant
        for t, s in zip(got, (lam, 1, lam), strict=True):
            assert (t - want(s)).applyfunc(sp.expand) == sp.zeros(3, 3), (variant, s)


def _closed_form() -> ClosedForm:
    """A hand-made closed form in the low-Re symbols (k and r appear, λ does not)."""
    L, k, r = LOW["L"], LOW["k"], LOW["r"]
    den = 2 + sp.cos(A1)
    na = sp.Matrix(3, 2, [L * sp.sin(A1), 0, r, L * k, sp.cos(A2), 1])
    nm = sp.Matrix(2, 2, [k, 0, 0, k * r])
    d1 = (-sp.sin(A1), sp.Matrix(3, 2, [L * sp.cos(A1), 0, 0, 0, 0, 0]), sp.zeros(2, 2))
    d2 = (sp.S.Zero, sp.Matrix(3, 2, [0, 0, 0, 0, -sp.sin(A2), 0]), sp.zeros(2, 2))
    return ClosedForm(den, na, nm, (d1, d2))


def _record(regime="low_re", variant=None, defaults=None) -> SwimmerDerivation:
    variant = variant or {"drag_model": "rft"}
    jac = tuple(sp.Matrix(3, 5, lambda i, j, n=n: int(i == j) * (n + 1)) for n in range(3))
    ten = tuple(sp.diag(1, 2, n) for n in range(3))
    poses = tuple(sp.Matrix([n, 0, 0]) for n in range(3))
    return SwimmerDerivation(regime, variant, poses, jac, ten, _closed_form(), defaults or {})


def test_the_record_on_a_hand_made_closed_form():
    d = _record()
    form = d.closed_form
    assert d.local_connection == form.connection / form.denominator
    assert d.metric == form.metric / form.denominator
    assert d.shape == ALPHA
    assert d.cache_inputs == {"regime": "low_re", "drag_model": "rft"}
    # the regime's symbols in their fixed order, those in A or M only (λ is in neither)
    assert d.free_parameters == (LOW["L"], LOW["k"], LOW["r"])
    symbols = d.symbols
    assert symbols == LOW and list(symbols) == ["L", "lamda", "k", "r"]
    symbols.clear()  # a copy: the module's table is untouched
    assert d.symbols == LOW
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.regime = "high_re"  # the record is read-only
    want = sp.zeros(5, 5)
    for j, t in zip(d.link_jacobians, d.link_tensors, strict=True):
        want += j.T * t * j
    assert d.omega == want


def test_parameter_values_are_exact_and_start_from_the_defaults():
    """Defaults filled in (length 1 in three links of 1/6 half-length, k = 2 per unit drag
    coefficient), overridden first by the defaults given to derive() and then by arguments."""
    d = _record()
    assert d.parameter_values() == {
        LOW["L"]: sp.Rational(1, 6),
        LOW["lamda"]: 1,
        LOW["k"]: 2,
        LOW["r"]: 2,
    }
    given = _record(defaults={"drag_ratio": 3, "length": 0.3})
    values = given.parameter_values()
    assert values[LOW["r"]] == 3 and values[LOW["L"]] == sp.Rational(1, 20)
    values = given.parameter_values(drag_ratio="2.5", drag_coefficient=0.5)
    assert values[LOW["r"]] == sp.Rational(5, 2) and values[LOW["k"]] == 1
    assert values[LOW["L"]] == sp.Rational(1, 20)
    assert all(isinstance(v, sp.Rational) for v in values.values())
    high = _record("high_re", {"added_mass": "paper"})
    assert high.parameter_values()[HIGH["kappa"]] == 1
    # paper and potential flow share one derivation, κ symbolic: κ = π/8 exactly
    assert high.parameter_values(added_mass="potential_flow")[HIGH["kappa"]] == sp.pi / 8


def test_another_structure_needs_its_own_derivation():
    """A structural option that selects another derivation is refused by name, with the call
    that derives it; its own value, or another one of the same structure, is fine."""
    d = _record()
    with pytest.raises(
        ParameterError,
        match=r"^parameter drag_model='kinematic_snake' needs its own derivation: "
        r"derive\('low_re', drag_model='kinematic_snake'\)$",
    ):
        d.parameter_values(drag_ratio=3, drag_model="kinematic_snake")
    assert d.parameter_values(drag_model="rft") == d.parameter_values()
    high = _record("high_re", {"added_mass": "paper"})
    with pytest.raises(ParameterError, match="added_mass='none' needs its own derivation"):
        high.parameter_values(added_mass="none")
    with pytest.raises(ParameterError, match="drag_ratio"):  # checked like every parameter
        d.parameter_values(drag_ratio=-1)


def test_derive_asks_the_cache_for_its_structure(monkeypatch):
    """What derive() hands the cache (entry name, inputs, coders) and what it keeps as
    numeric defaults; the cached parts become the record unchanged."""
    asked = []
    parts = _record()
    cached = (parts.link_poses, parts.link_jacobians, parts.link_tensors, parts.closed_form)

    def memoize(name, inputs, compute, encode, decode):
        asked.append((name, inputs, encode, decode))
        assert callable(compute)
        return cached

    monkeypatch.setattr(swimmer.cache, "memoize", memoize)
    d = swimmer.derive("low_re", drag_ratio=3, drag_model="kinematic_snake")
    assert asked == [
        (
            "low_re-kinematic_snake",
            {"regime": "low_re", "drag_model": "kinematic_snake"},
            swimmer._encode,
            swimmer._decode,
        )
    ]
    assert d.regime == "low_re" and d.variant == {"drag_model": "kinematic_snake"}
    assert d.defaults == {"drag_ratio": 3}
    assert (d.link_poses, d.link_jacobians, d.link_tensors, d.closed_form) == cached
    swimmer.derive("high_re", added_mass="potential_flow", fluid_density=2)
    assert asked[-1][:2] == (
        "high_re-ideal_fluid",
        {"regime": "high_re", "added_mass": "ideal_fluid"},
    )
    with pytest.raises(ParameterError, match="unknown regime 'mid_re'"):
        swimmer.derive("mid_re")
    with pytest.raises(ParameterError, match="drag_ratio"):
        swimmer.derive("low_re", drag_ratio=0)
    assert len(asked) == 2  # refused before the cache is asked


def test_the_cache_entry_round_trips_and_its_shapes_are_checked():
    """The entry reader rebuilds every part exactly and checks every part's shape."""
    d = _record()
    parts = (d.link_poses, d.link_jacobians, d.link_tensors, d.closed_form)
    good = json.loads(json.dumps(swimmer._encode(parts)))
    assert set(good) == {"link_poses", "link_jacobians", "link_tensors", "closed_form"}
    poses, jac, ten, form = swimmer._decode(good)
    assert (poses, jac, ten) == parts[:3]
    assert form == d.closed_form
    scalar = serial.encode(sp.Integer(1))
    pose, jac_trees = good["link_poses"][0], good["link_jacobians"]
    bad = [
        ("link_poses: expected three 3×1", {"link_poses": good["link_poses"][:2]}),
        ("link_poses: expected three", {"link_poses": [*good["link_poses"], pose]}),
        (
            "link_jacobians: expected three 3×5",
            {"link_jacobians": [good["link_jacobians"][0], pose, good["link_jacobians"][2]]},
        ),
        ("link_tensors: expected three 3×3", {"link_tensors": [*good["link_tensors"][:2], scalar]}),
        (
            "link_tensors: expected three",
            {"link_tensors": [*jac_trees[:2], good["link_tensors"][0]]},
        ),
        ("closed_form: expected 33", {"closed_form": good["closed_form"][:-1]}),
        ("closed_form: expected 33", {"closed_form": [*good["closed_form"], scalar]}),
        ("closed_form: expected 33 expressions", {"closed_form": [pose, *good["closed_form"][1:]]}),
        (
            "closed_form: expected 33 expressions",
            {"closed_form": [*good["closed_form"][:-1], pose]},
        ),
    ]
    for message, change in bad:
        with pytest.raises(serial.DecodeError, match=message):
            swimmer._decode({**good, **change})


def test_entry_names_and_numbers():
    assert entry_index("2,1") == entry_index(" theta , alpha2 ") == (2, 1)
    assert entry_index("0,0") == entry_index("x,alpha1") == (0, 0)
    assert entry_index("1,alpha2") == entry_index("y,1") == (1, 1)
    refused = {
        "3,0": "entry row '3' must be 0..2 or one of x, y, theta",
        "5,0": "entry row '5'",
        "0,2": "entry column '2' must be 0..1 or one of alpha1, alpha2",
        "-1,0": "entry row '-1'",
        "alpha1,x": "entry row 'alpha1'",
        "1,1,1": "entry '1,1,1' must be ROW,COL",
        "2": "entry '2' must be ROW,COL",
    }
    for text, message in refused.items():
        with pytest.raises(ParameterError, match=f"^{message}"):
            entry_index(text)
