"""Kinematics of a planar chain of rigid links, derived symbolically from link poses.

Conventions
-----------
* SE(2) elements are 3×3 homogeneous matrices; twists are ordered (x, y, θ), translation first.
* Body velocity ξ = (g⁻¹ ġ)^∨ (left-trivialised, "body" twist), radians.
* The system body frame sits at the centre of the *base* link. Joint angle φ_j is the angle of
  link j+1 relative to link j, counted from tail to head. For the three-link swimmer with the
  middle link as base, (φ1, φ2) = (α1, α2): link 1 (tail) lies at −α1, link 3 (head) at +α2.
* Link i's body velocity is ξ_i = J_i(r) [ξ; ṙ] with J_i a 3×(3+n) matrix, n = number of joints.
"""

from collections.abc import Sequence

import sympy as sp


def se2(x, y, theta) -> sp.Matrix:
    """Homogeneous matrix of the SE(2) element (x, y, θ)."""
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, -s, x], [s, c, y], [0, 0, 1]])


def hat(v: Sequence) -> sp.Matrix:
    """se(2) twist (vx, vy, ω) → 3×3 matrix."""
    vx, vy, w = v
    return sp.Matrix([[0, -w, vx], [w, 0, vy], [0, 0, 0]])


def vee(m: sp.Matrix) -> sp.Matrix:
    """3×3 se(2) matrix → twist (vx, vy, ω)."""
    return sp.Matrix([m[0, 2], m[1, 2], m[1, 0]])


def se2_inverse(g: sp.Matrix) -> sp.Matrix:
    """Inverse of a homogeneous SE(2) matrix (exact, no general matrix inversion)."""
    rt = g[:2, :2].T
    p = -rt * g[:2, 2]
    return sp.Matrix([[rt[0, 0], rt[0, 1], p[0]], [rt[1, 0], rt[1, 1], p[1]], [0, 0, 1]])


def link_poses(half_lengths: Sequence, joint_angles: Sequence, base: int) -> list[sp.Matrix]:
    """Pose of every link centre in the base-link frame.

    Link i spans ±half_lengths[i] along its own x axis; joint j joins link j to link j+1.
    """
    n_links = len(half_lengths)
    if len(joint_angles) != n_links - 1:
        raise ValueError(
            f"a chain of {n_links} links needs {n_links - 1} joint angles, got {len(joint_angles)}"
        )
    if not 0 <= base < n_links:
        raise ValueError(f"base link index must be in [0, {n_links - 1}], got {base}")
    poses: list[sp.Matrix | None] = [None] * n_links
    poses[base] = sp.eye(3)
    for i in range(base + 1, n_links):  # head-ward: joint at the front end of link i-1
        poses[i] = (
            poses[i - 1]
            * se2(half_lengths[i - 1], 0, 0)
            * se2(0, 0, joint_angles[i - 1])
            * se2(half_lengths[i], 0, 0)
        )
    for i in range(base - 1, -1, -1):  # tail-ward: joint at the back end of link i+1
        poses[i] = (
            poses[i + 1]
            * se2(-half_lengths[i + 1], 0, 0)
            * se2(0, 0, -joint_angles[i])
            * se2(-half_lengths[i], 0, 0)
        )
    return [sp.simplify(p) for p in poses]


def link_angles(joint_angles: Sequence, base: int) -> list:
    """Orientation of each link relative to the base link (unwrapped sums of joint angles)."""
    n_links = len(joint_angles) + 1
    return [
        sum(joint_angles[base:i], sp.S.Zero) if i >= base else -sum(joint_angles[i:base], sp.S.Zero)
        for i in range(n_links)
    ]


def link_jacobian(pose: sp.Matrix, shape: Sequence[sp.Symbol]) -> sp.Matrix:
    """J with ξ_link = J [ξ; ṙ] for a link whose pose in the body frame is ``pose(r)``.

    ξ_link^ = g⁻¹ ξ^ g + g⁻¹ ∂g/∂r_j ṙ_j, so column k of the ξ block is vee(g⁻¹ e_k^ g)
    (the adjoint Ad_{g⁻¹}) and column j of the shape block is vee(g⁻¹ ∂g/∂r_j).
    """
    g_inv = se2_inverse(pose)
    columns = [vee(g_inv * hat(e) * pose) for e in sp.eye(3).columnspace()]
    columns += [vee(g_inv * pose.diff(q)) for q in shape]
    return sp.Matrix.hstack(*columns).applyfunc(sp.trigsimp)


def chain_jacobians(
    half_lengths: Sequence, joint_angles: Sequence[sp.Symbol], base: int
) -> list[sp.Matrix]:
    """Body-velocity Jacobians J_i(r) of all links of a chain (see module conventions)."""
    poses = link_poses(half_lengths, joint_angles, base)
    return [link_jacobian(p, joint_angles) for p in poses]
