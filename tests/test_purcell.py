"""The Purcell sweep's exact peak and reversal (issue 16): independent checks of Δx(a), its
sensitivity, and the roots the summary and the paper quote."""

import dataclasses
import types

import numpy as np
import pytest

from swimgeom.model import gait, purcell, strokes
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid

TOL = purcell.EXACT_TOLERANCE  # the Purcell integrations' tolerance (the sweep step's)


@pytest.fixture(scope="module")
def swimmers(models):
    return {
        regime: (models[regime], optimize(models[regime], Grid(31)))
        for regime in ("low_re", "high_re")
    }


def sweep(numeric, coords, amplitudes):
    dx = [purcell.displacement(numeric, a, 1.0, TOL)[0] for a in amplitudes]
    bvi = [purcell.bvi(coords, numeric, a, 1.0, TOL)[0] if a > 0 else 0.0 for a in amplitudes]
    return dx, bvi


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
@pytest.mark.parametrize("a", [0.4, 1.3, 2.1])
def test_displacement_matches_the_magnus_integrator(models, regime, a):
    """Chebyshev quadrature of the nested integrals vs the SE(2) Magnus integrator."""
    stroke = strokes.purcell_square(a)
    true = gait.integrate(gait.original_frame(models[regime]), stroke, tol=1e-13)
    dx = purcell.displacement(models[regime], a, 1.0, TOL)[0]
    assert dx == pytest.approx(true.displacement[0], abs=1e-12)


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
@pytest.mark.parametrize("a", [0.4, 1.3, 2.1])
def test_bvi_matches_the_magnus_integrator(swimmers, regime, a):
    """The panel rule's line integral vs the BVI the Magnus integrator accumulates."""
    numeric, coords = swimmers[regime]
    opt = gait.integrate(coords.body_velocity(numeric), strokes.purcell_square(a), tol=1e-13)
    assert purcell.bvi(coords, numeric, a, 1.0, TOL)[0] == pytest.approx(opt.bvi[0], abs=1e-12)


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_a_swimmer_twice_as_long_moves_as_many_body_lengths(swimmers, regime):
    """Δx, dΔx/da, the BVI and dBVI/da are in body lengths: a swimmer of length 2 (the same
    shape, scaled) gives its Magnus integration's values over 2, and the unit one's slopes."""
    from swimgeom.model.connection import connection

    long = connection(regime, {"length": 2.0})
    coords = optimize(long, Grid(31))
    numeric, unit_coords = swimmers[regime]
    square = strokes.purcell_square(1.3)
    true = gait.integrate(gait.original_frame(long), square, tol=1e-13).displacement[0] / 2
    opt = gait.integrate(coords.body_velocity(long), square, tol=1e-13).bvi[0] / 2
    dx, slope = purcell.displacement(long, 1.3, 2.0, TOL)
    assert dx == pytest.approx(true, abs=1e-12)
    assert slope == pytest.approx(purcell.displacement(numeric, 1.3, 1.0, TOL)[1], abs=1e-12)
    bvi, rim = purcell.bvi(coords, long, 1.3, 2.0, TOL)
    assert bvi == pytest.approx(opt, abs=1e-12)
    assert rim == pytest.approx(purcell.bvi(unit_coords, numeric, 1.3, 1.0, TOL)[1], abs=1e-12)


def _central_differences_agree(f):
    """f(a) → (value, derivative): the derivative against central differences of the value
    (error O(h²) ≈ 1e-10) at two amplitudes."""
    h = 1e-5
    for a in (0.7, 1.6):
        fd = (f(a + h)[0] - f(a - h)[0]) / (2 * h)
        assert f(a)[1] == pytest.approx(fd, abs=1e-9)


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_displacement_sensitivity_is_its_derivative(models, regime):
    """dΔx/da from the variational equations (exact ∂A)."""
    _central_differences_agree(lambda x: purcell.displacement(models[regime], x, 1.0, TOL))


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_bvi_sensitivity_is_its_derivative(swimmers, regime):
    """dBVI/da from Stokes' rim integral."""
    numeric, coords = swimmers[regime]
    _central_differences_agree(lambda x: purcell.bvi(coords, numeric, x, 1.0, TOL))


@pytest.mark.slow  # two sweeps and eight root searches per regime: about 15 s each
@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_exact_roots(swimmers, regime):
    numeric, coords = swimmers[regime]
    coarse = np.arange(0.0, 2.25 + 1e-9, 0.125)
    fine = np.arange(0.0, 2.25 + 1e-9, 0.0625)
    results = []
    for amplitudes in (coarse, fine):
        dx, bvi = sweep(numeric, coords, amplitudes)
        results.append(purcell.exact_summary(numeric, coords, amplitudes, dx, bvi, 1.0))
    s, refined = results
    dx, _ = sweep(numeric, coords, coarse)
    i = int(np.argmax(dx))
    # the exact peak lies between the samples either side of the sampled one and beats all
    assert coarse[i - 1] < s["peak_amplitude"] < coarse[i + 1]
    assert s["peak_dx"] >= max(dx)
    slope_at_peak = purcell.displacement(numeric, s["peak_amplitude"], 1.0, TOL)[1]
    assert slope_at_peak == pytest.approx(0, abs=1e-11)
    # Δx vanishes at the reported reversal
    assert abs(purcell.displacement(numeric, s["sign_reversal_amplitude"], 1.0, TOL)[0]) < 1e-9
    assert abs(purcell.bvi(coords, numeric, s["bvi_optimized_zero_amplitude"], 1.0, TOL)[0]) < 1e-9
    # refining the sampling moves nothing beyond the stated accuracy
    for key in (
        "peak_amplitude",
        "sign_reversal_amplitude",
        "bvi_optimized_peak_amplitude",
        "bvi_optimized_zero_amplitude",
    ):
        accuracy = s[key + "_accuracy"]
        assert 0 < accuracy < 1e-8
        assert abs(s[key] - refined[key]) <= accuracy + refined[key + "_accuracy"], key


def _a_sin_a(a, tol):
    """f(a, tol) → (value, slope) of the curve a sin a, exact whatever the tolerance."""
    return a * np.sin(a), np.sin(a) + a * np.cos(a)


def _refine_sampled(f, amplitudes, tol=1e-13):
    """:func:`purcell.refine` of the curve f sampled (exactly, tol 0) at ``amplitudes``."""
    return purcell.refine(amplitudes, [f(a, 0)[0] for a in amplitudes], f, tol)


def test_refine_brackets_the_sampled_peak_and_the_first_fall_after_it():
    """a sin a on [0, 10]: a local bump falls through zero at π before the highest peak (near
    7.98, where tan a = −a), which falls through zero at 3π. The peak is bracketed by the
    samples either side of the highest one, the zero by the first fall after the peak."""
    peak, zero = _refine_sampled(_a_sin_a, np.arange(0, 10 + 1e-9, 0.25))
    assert 7.75 < peak.amplitude < 8.25
    assert abs(_a_sin_a(peak.amplitude, 0)[1]) < 1e-11  # the slope vanishes there
    assert peak.value == _a_sin_a(peak.amplitude, 0)[0]
    assert zero.amplitude == pytest.approx(3 * np.pi, abs=zero.accuracy)
    assert zero.value == _a_sin_a(zero.amplitude, 0)[0]
    for root in (peak, zero):  # an exact curve: the bracket tolerance and tol over the slope
        assert 2 * purcell._XTOL < root.accuracy < 1e-10


def test_the_peak_is_found_on_either_side_of_the_highest_sample():
    """The peak of a sin a (near 7.9787, where tan a = −a) lies before or after the highest
    sample, at an even or an odd index: the bracket is the samples either side of it."""
    cases = set()
    # the last two: the highest sample second and second to last (a bracket one sample wider
    # would wrap round to the end, or run past it)
    for amplitudes in [np.arange(s, 9.0, 0.1) for s in (7.0, 7.05, 7.1, 7.15, 7.2)] + [
        np.arange(7.85, 8.2, 0.1),
        np.arange(7.75, 8.1, 0.1),
    ]:
        i = int(np.argmax(amplitudes * np.sin(amplitudes)))
        peak, _ = _refine_sampled(_a_sin_a, amplitudes)
        assert peak.amplitude == pytest.approx(7.978665712413241, abs=1e-11), amplitudes
        cases.add((i % 2, bool(amplitudes[i] < peak.amplitude)))
    assert cases == {(0, True), (0, False), (1, True), (1, False)}  # each parity, each side


def test_root_accuracy_is_the_change_at_a_hundred_times_tighter_tolerance():
    """The tolerances a root search asks of its curve: tol for the root, tol/100 for the
    accuracy's tighter pass, never another."""
    asked = set()

    def f(a, tol):
        asked.add(tol)
        return _a_sin_a(a, tol)

    root = purcell._root(lambda x, t: f(x, t)[0], 3.0, 3.3, lambda x: f(x, 1e-9)[0], 1e-9)
    assert root.amplitude == pytest.approx(np.pi, abs=root.accuracy)
    assert asked == {1e-9, 1e-9 / 100}
    with pytest.raises(dataclasses.FrozenInstanceError):
        root.accuracy = 0.0  # a root is read-only


def test_root_accuracy_covers_an_error_that_scales_with_the_tolerance():
    """A shallow curve computed with an error of ±40 tol (the root moves with the tolerance):
    the stated accuracy bounds the distance to the exact root, 2.1, of a (2.1 − a) / 10, and
    is within 5 % of it (the slope in tol / slope is the bracket's secant)."""

    for sign in (1, -1):  # the root found beyond the exact one, or short of it

        def f(a, tol, sign=sign):
            return a * (2.1 - a) / 10 + sign * 40 * tol, (2.1 - 2 * a) / 10

        peak, zero = _refine_sampled(f, np.arange(0, 2.5 + 1e-9, 0.25), tol=1e-9)
        assert peak.amplitude == pytest.approx(1.05, abs=peak.accuracy)
        error = abs(zero.amplitude - 2.1)
        assert error > 1e-7  # the error is visible, bounded, and the bound is tight
        assert error < zero.accuracy < 1.05 * error


def test_refine_finds_no_peak_at_an_end_of_the_sampling():
    """Rising throughout: neither root, in a long sweep too. Falling from the first sample
    (a sin a from a = 2): no peak, and the zero at π. Falling from 0: neither."""
    assert _refine_sampled(_a_sin_a, np.arange(0, 1.5, 0.25)) == (None, None)
    assert _refine_sampled(_a_sin_a, np.linspace(0, 1.5, 300)) == (None, None)
    peak, zero = _refine_sampled(_a_sin_a, np.arange(2, 3.5, 0.25))
    assert peak is None
    assert zero.amplitude == pytest.approx(np.pi, abs=zero.accuracy)
    # falling from zero at the first sample (a swimmer that goes backwards from the start):
    # a value of 0 is not a fall through zero, so there is no reversal either
    assert _refine_sampled(lambda a, tol: (-a * a, -2 * a), np.arange(0, 2, 0.25)) == (None, None)


def test_a_zero_at_a_sample_and_an_exact_curves_accuracy():
    """A fall onto zero is a fall through it: 1 − a sampled at 0, 0.5, 1, 1.5 reverses at
    1. A curve computed exactly (0.1 − a)/2, reversing in the first bracket [0, 0.25]: the
    accuracy is the two searches' bracket tolerance plus tol over the slope, 2·xtol + 2 tol."""
    _, zero = _refine_sampled(lambda a, tol: (1 - a, -1.0), np.arange(0, 2, 0.5))
    assert zero.amplitude == 1.0
    tol = 5e-13  # both terms of the accuracy count
    _, zero = _refine_sampled(lambda a, tol: ((0.1 - a) / 2, -0.5), np.arange(0, 1, 0.25), tol)
    assert zero.amplitude == pytest.approx(0.1, abs=zero.accuracy)
    assert zero.accuracy == pytest.approx(2 * purcell._XTOL + tol / 0.5, rel=1e-9, abs=0)
    _, zero = _refine_sampled(lambda a, tol: ((0.1 - a) / 2, -0.5), np.arange(0, 1, 0.25), 0.0)
    assert zero.accuracy == 2 * purcell._XTOL  # tolerance 0: met at roundoff, and allowed


@pytest.mark.parametrize("tol", [-1e-13, float("nan")])
def test_a_tolerance_that_is_not_a_number_at_least_zero_is_refused(tol):
    with pytest.raises(ValueError, match="tolerance must be a number >= 0, got"):
        _refine_sampled(_a_sin_a, np.arange(2, 3.5, 0.25), tol)


def test_no_bracket_gives_none(swimmers):
    numeric, coords = swimmers["low_re"]
    amplitudes = np.array([0.0, 0.5, 1.0])  # rising throughout: no peak, no reversal
    dx, bvi = sweep(numeric, coords, amplitudes)
    s = purcell.exact_summary(numeric, coords, amplitudes, dx, bvi, 1.0)
    assert s["peak_amplitude"] is None and s["sign_reversal_amplitude"] is None


def test_a_tolerance_below_roundoff_is_met_at_roundoff():
    """The Brent roots' tighter pass asks 1e-15 of values near 1, which successive
    refinements meet only by luck (the CI workflow once failed on it at the high-Re reversal):
    a tolerance under the roundoff floor converges there, and the result agrees with the
    1e-13 one to that floor."""
    from swimgeom.model.connection import connection

    n = connection("high_re", {"added_mass": "potential_flow"})
    tight = purcell.displacement(n, 2.03257, 1.0, 1e-300)
    loose = purcell.displacement(n, 2.03257, 1.0, 1e-13)
    np.testing.assert_allclose(tight, loose, rtol=0, atol=1e-13)
    assert purcell._converged(np.array([1.0]), np.array([1.0 + 1e-14]), 1e-300)
    assert not purcell._converged(np.array([1.0]), np.array([1.0 + 1e-13]), 1e-300)
    # the floor is relative: ROUNDOFF (1 + |value|), 1.6e-13 at 10
    assert purcell._converged(np.array([10.0]), np.array([10.0 + 1e-13]), 1e-300)
    assert not purcell._converged(np.array([10.0]), np.array([10.0 + 2e-13]), 1e-300)
    # at 0 the floor is ROUNDOFF itself, and agreement means a difference below it
    floor = purcell.ROUNDOFF
    assert purcell._converged(np.array([0.0]), np.array([0.9 * floor]), 1e-300)
    assert not purcell._converged(np.array([0.0]), np.array([floor]), 1e-300)
    assert not purcell._converged(np.array([0.0]), np.array([floor]), floor)  # the tol: the same


def test_refinement_that_never_agrees_is_reported_not_returned(monkeypatch):
    """Results that change at every refinement (noise) end in a RuntimeError naming the
    amplitude and the tolerance, never in a returned number."""
    rng = np.random.default_rng(0)
    monkeypatch.setattr(purcell, "_edge_pass", lambda *args: rng.normal(size=4))
    with pytest.raises(RuntimeError, match="Purcell displacement at a = 0.7 did not converge"):
        purcell.displacement(None, 0.7, 1.0, TOL)

    def noise(numeric, a1, a2):
        n = len(a1)
        return types.SimpleNamespace(
            fields=rng.normal(size=(n, 3, 2)), curl=rng.normal(size=(n, 3))
        )

    coords = types.SimpleNamespace(grid=types.SimpleNamespace(axis=np.linspace(-1, 1, 5)))
    coords.height_functions = noise
    with pytest.raises(RuntimeError, match="optimized BVI at a = 0.7 did not converge to 1e-09"):
        purcell.bvi(coords, None, 0.7, 1.0, tol=1e-9)
