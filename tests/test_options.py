"""model/options.py: the amplitude lists and shapes the model steps and the workflow's
pre-flight check accept, and each refusal by name, at every edge."""

import numpy as np
import pytest

from swimgeom.derivation.parameters import ParameterError
from swimgeom.model.options import MAX_AMPLITUDES, amplitudes, shape_pair


@pytest.mark.parametrize(
    "text, half_width, want",
    [
        ("0:1:0.25", np.inf, [0, 0.25, 0.5, 0.75, 1]),
        ("0.5:2:0.5", np.inf, [0.5, 1, 1.5, 2]),
        ("0:0.3:0.1", np.inf, [0, 0.1, 0.2, 0.3]),  # (0.3 − 0)/0.1 = 2.9999…: rounded
        ("0.7:0.7:0.1", np.inf, [0.7]),  # stop = start
        ("0.1,0.2,1.5", 1.5, [0.1, 0.2, 1.5]),  # the grid's edge is inside
        ("0", 1.0, [0.0]),
    ],
)
def test_amplitudes_are_parsed(text, half_width, want):
    np.testing.assert_allclose(amplitudes(text, half_width), want, rtol=0, atol=1e-15)


def test_the_largest_sweep_allowed():
    assert len(amplitudes(f"0:{MAX_AMPLITUDES - 1}:1")) == MAX_AMPLITUDES
    with pytest.raises(
        ParameterError, match=f"give 1e\\+04 amplitudes, more than {MAX_AMPLITUDES}"
    ):
        amplitudes(f"0:{MAX_AMPLITUDES}:1")


@pytest.mark.parametrize(
    "text, half_width, message",
    [
        ("0:1", np.inf, "must be START:STOP:STEP"),
        ("0:1:0.1:2", np.inf, "must be START:STOP:STEP"),
        ("0:1:0", np.inf, r"\(step > 0\)"),
        ("0:1:-0.1", np.inf, r"\(step > 0\)"),
        ("1:0.5:0.1", np.inf, "must be START:STOP:STEP"),
        ("a,b", np.inf, "or a list a1,a2"),
        ("0,nan", np.inf, "must be finite numbers"),
        ("0:inf:1", np.inf, "must be finite numbers"),
        ("-0.5,0.2", np.inf, r"must lie in \[0, inf\] rad$"),
        ("-1.5:0:0.5", np.inf, r"must lie in \[0, inf\] rad$"),
        ("0,1.6", 1.5, r"must lie in \[0, 1.5\] rad \(the optimized-coordinate grid\)"),
    ],
)
def test_bad_amplitudes_are_refused_by_name(text, half_width, message):
    with pytest.raises(ParameterError, match=message):
        amplitudes(text, half_width)


def test_shapes_are_parsed_inside_the_grid():
    assert shape_pair("0.1,-0.2", 1.0) == (0.1, -0.2)
    assert shape_pair("1.5,-1.5", 1.5) == (1.5, -1.5)  # the edge is inside


@pytest.mark.parametrize(
    "item, message",
    [
        ("0.1", "must be ALPHA1,ALPHA2 in radians"),
        ("0.1,0.2,0.3", "must be ALPHA1,ALPHA2 in radians"),
        ("a,0.2", "must be ALPHA1,ALPHA2 in radians"),
        ("1.6,0", r"outside the optimized-coordinate grid ±1.5 rad"),
        ("0,-1.6", r"outside the optimized-coordinate grid ±1.5 rad"),
        ("nan,0", "outside the optimized-coordinate grid"),
    ],
)
def test_bad_shapes_are_refused_by_name(item, message):
    with pytest.raises(ParameterError, match=message):
        shape_pair(item, 1.5)
