"""The chain kinematics of derivation/kinematics.py on chains other than the swimmer's (any
number of links, any base), against numeric forward kinematics written as vector sums and link
velocities taken by finite differences of the world poses."""

import numpy as np
import pytest
import sympy as sp
from conftest import se2_matrix, twist_matrix
from scipy.linalg import expm

from swimgeom.derivation import kinematics as kin

SLOW = pytest.mark.slow  # SymPy's simplification of the longer chains: 2–4 s each
CHAINS = [  # (half-lengths, base)
    ((0.2, 0.35, 0.25), 2),  # the head as base
    pytest.param((0.2, 0.35, 0.25), 0, marks=SLOW),  # the tail as base
    pytest.param((0.3, 0.2, 0.45, 0.25), 1, marks=SLOW),
    pytest.param((0.15, 0.35, 0.2, 0.3, 0.1), 2, marks=SLOW),
]


def centres(half, phi, base):
    """(x, y, θ) of every link centre in the base frame: walk the joints, each link's centre a
    half-length from its joints along its own direction."""
    n = len(half)
    out = np.zeros((n, 3))
    for i in range(base + 1, n):
        t = out[i - 1, 2] + phi[i - 1]
        d0, d1 = np.array([np.cos(out[i - 1, 2]), np.sin(out[i - 1, 2])]), [np.cos(t), np.sin(t)]
        out[i] = [*(out[i - 1, :2] + half[i - 1] * d0 + half[i] * np.array(d1)), t]
    for i in range(base - 1, -1, -1):
        t = out[i + 1, 2] - phi[i]
        d0, d1 = np.array([np.cos(out[i + 1, 2]), np.sin(out[i + 1, 2])]), [np.cos(t), np.sin(t)]
        out[i] = [*(out[i + 1, :2] - half[i + 1] * d0 - half[i] * np.array(d1)), t]
    return out


@pytest.mark.parametrize("half,base", CHAINS)
def test_chain_poses_angles_and_jacobians_match_numeric_kinematics(half, base):
    rng = np.random.default_rng(len(half) * 10 + base)
    phi_s = sp.symbols(f"phi1:{len(half)}", real=True)
    poses = kin.link_poses(half, phi_s, base)
    angles = kin.link_angles(phi_s, base)
    jacobians = kin.chain_jacobians(half, phi_s, base)
    for _ in range(3):
        phi = rng.uniform(-1.2, 1.2, len(half) - 1)
        at = dict(zip(phi_s, phi, strict=True))
        want = centres(half, phi, base)
        for i, (g, a) in enumerate(zip(poses, angles, strict=True)):
            got = np.array(g.evalf(subs=at), dtype=float)
            np.testing.assert_allclose(got, se2_matrix(*want[i]), atol=1e-13)
            assert abs(float(a.subs(at)) - want[i, 2]) < 1e-13
        # a link's body velocity when the base moves with ξ and the joints with ṙ
        xi, rdot, h = rng.normal(size=3), rng.normal(size=len(phi)), 1e-5
        for i, jac in enumerate(jacobians):

            def world(t, i=i, xi=xi, phi=phi, rdot=rdot):
                return expm(t * twist_matrix(xi)) @ se2_matrix(
                    *centres(half, phi + t * rdot, base)[i]
                )

            gdot = (world(h) - world(-h)) / (2 * h)
            body = np.linalg.solve(world(0.0), gdot)
            want_v = [body[0, 2], body[1, 2], body[1, 0]]
            got_v = np.array(jac.evalf(subs=at), dtype=float) @ np.concatenate([xi, rdot])
            np.testing.assert_allclose(got_v, want_v, atol=1e-8)


@pytest.mark.slow  # 1.4 s of SymPy
def test_poses_of_a_longer_chain_with_the_head_as_base():
    """Three tail-ward steps (its Jacobians would take SymPy half a minute)."""
    half = [sp.Rational(3, 10), sp.Rational(1, 5), sp.Rational(9, 20), sp.Rational(1, 4)]
    phi_s = sp.symbols("phi1:4", real=True)
    poses = kin.link_poses(half, phi_s, 3)
    phi = np.array([0.7, -1.1, 0.4])
    want = centres([float(h) for h in half], phi, 3)
    for g, w in zip(poses, want, strict=True):
        got = np.array(g.evalf(subs=dict(zip(phi_s, phi, strict=True))), dtype=float)
        np.testing.assert_allclose(got, se2_matrix(*w), atol=1e-13)


def test_se2_inverse_is_the_inverse():
    x, y, t = sp.symbols("x y theta", real=True)
    g = kin.se2(x, y, t)
    assert sp.simplify(kin.se2_inverse(g) * g - sp.eye(3)) == sp.zeros(3)
    assert sp.simplify(g * kin.se2_inverse(g) - sp.eye(3)) == sp.zeros(3)
    v = sp.symbols("vx vy w", real=True)
    assert kin.vee(kin.hat(v)) == sp.Matrix(v)


@pytest.mark.parametrize(
    "angles,base,message",
    [
        (2, 1, "a chain of 4 links needs 3 joint angles, got 2"),
        (4, 1, "a chain of 4 links needs 3 joint angles, got 4"),
        (3, 4, "base link index must be in [0, 3], got 4"),
        (3, 7, "base link index must be in [0, 3], got 7"),
        (3, -1, "base link index must be in [0, 3], got -1"),
    ],
)
def test_bad_chains_are_named(angles, base, message):
    with pytest.raises(ValueError) as err:
        kin.link_poses([1, 1, 1, 1], sp.symbols(f"p0:{angles}"), base)
    assert str(err.value) == message
