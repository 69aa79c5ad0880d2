"""Stroke classes of model/strokes.py: positions and velocities against closed forms, and every
refusal of a bad stroke or stroke record, by name."""

import dataclasses
import json

import numpy as np
import pytest

from swimgeom.model import strokes

T = np.linspace(0, 1, 41)


def test_polygon_walks_each_edge_in_equal_time():
    v = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]])
    p = strokes.Polygon(v)
    np.testing.assert_allclose(p.breaks, [0, 1 / 3, 2 / 3, 1])
    np.testing.assert_allclose(
        p.position([0, 1 / 6, 1 / 3, 0.5, 5 / 6, 1]),
        [[0, 0], [1, 0], [2, 0], [2, 0.5], [1, 0.5], [0, 0]],
        atol=1e-15,
    )
    np.testing.assert_allclose(p.velocity([0.1, 0.5, 0.9]), [[6, 0], [0, 3], [-6, -3]])


def test_fourier_ellipse_and_its_derivative():
    e = strokes.ellipse((0.1, -0.2), (0.8, 0.3), tilt=0.4, clockwise=True)
    u, w = np.array([np.cos(0.4), np.sin(0.4)]), np.array([-np.sin(0.4), np.cos(0.4)])
    ph = 2 * np.pi * T[:, None]
    want = [0.1, -0.2] + 0.8 * np.cos(ph) * u - 0.3 * np.sin(ph) * w
    np.testing.assert_allclose(e.position(T), want, atol=1e-15)
    h = 1e-6
    fd = (e.position(T + h) - e.position(T - h)) / (2 * h)
    np.testing.assert_allclose(e.velocity(T), fd, atol=1e-8)
    anti = strokes.circle((0, 0), 0.5, clockwise=False).position(0.25)
    np.testing.assert_allclose(anti, [0, 0.5], atol=1e-15)


def test_sampled_closes_its_loop_once_and_interpolates():
    ring = np.c_[np.cos(2 * np.pi * T[:-1]), np.sin(2 * np.pi * T[:-1])]
    closed = strokes.Sampled(np.vstack([ring, ring[:1]]))  # the repeated first point dropped
    assert len(closed.points) == len(ring)
    np.testing.assert_allclose(closed.position(T[:-1]), ring, atol=1e-14)
    np.testing.assert_allclose(closed.position(0.0), closed.position(1.0), atol=1e-15)
    mid = closed.position(T[:-1] + 0.0125)
    np.testing.assert_allclose(np.hypot(*mid.T), 1, atol=1e-5)  # the spline stays on the circle


@pytest.mark.parametrize(
    "make,message",
    [
        (lambda: strokes.Polygon([[0, 0], [1, 1]]), r"Polygon needs an \(N ≥ 3, 2\) array"),
        (lambda: strokes.Polygon(np.zeros((4, 3))), r"got shape \(4, 3\)"),
        (lambda: strokes.Polygon(np.zeros((4, 1))), r"got shape \(4, 1\)"),
        (lambda: strokes.Polygon(np.zeros(6)), r"got shape \(6,\)"),
        (lambda: strokes.Sampled(np.zeros((3, 2, 2))), r"got shape \(3, 2, 2\)"),
        (lambda: strokes.Sampled([[0, 0], [1, np.nan], [0, 1]]), "Sampled stroke contains NaN"),
        (lambda: strokes.Fourier([0, 0], [[np.inf, 0]], [[0, 0]]), "coefficient cos contains"),
        (lambda: strokes.Fourier([0, 0], [[1, 0]], [[0, 0], [0, 1]]), "must both have shape"),
        (lambda: strokes.Fourier([0, 0], [[1, 0], [0, 1]], [[0, 0]]), r"\(2, 2\) and \(1, 2\)"),
        (lambda: strokes.Fourier([0, 0], [[1, 0, 2]], [[0, 0, 1]]), "must both have shape"),
        (lambda: strokes.Fourier([0, 0], [[1]], [[0]]), r"got \(1, 1\) and \(1, 1\)"),
        (lambda: strokes.Fourier([0, 0], np.ones((1, 2, 2)), np.ones((1, 2, 2))), "shape"),
        (lambda: strokes.Fourier([0, 0], np.ones((0, 2)), np.ones((0, 2))), "order ≥ 1"),
        # a column of two means once broadcast silently to the wrong stroke
        (lambda: strokes.Fourier([[1], [2]], [[1, 0]], [[0, 1]]), r"got shape \(2, 1\)"),
        (lambda: strokes.Fourier([1], [[1, 0]], [[0, 1]]), r"mean must be \[alpha1, alpha2\]"),
    ],
)
def test_bad_strokes_are_refused(make, message):
    with pytest.raises(ValueError, match=message):
        make()


@pytest.mark.parametrize(
    "record,message",
    [
        ([1, 2], "stroke must be an object with a 'kind'"),
        ({"kind": "spline"}, "stroke kind must be 'polygon' or 'fourier', got 'spline'"),
        ({"kind": "circle"}, "stroke kind must be 'polygon' or 'fourier', got 'circle'"),
        ({"vertices": [[0, 0], [1, 0], [0, 1]]}, "stroke kind must be .*, got None"),
        ({"kind": "polygon", "vertices": "0,0"}, "a list of at most 10000 vertices"),
        ({"kind": "polygon", "vertices": [[0, 0]] * 10_001}, "a list of at most 10000 vertices"),
        ({"kind": "polygon", "vertices": [[0, 0], [1, "1"], [0, 1]]}, "numbers only"),
        ({"kind": "polygon", "vertices": [[0, 0], [1, True], [0, 1]]}, "numbers only"),
        ({"kind": "polygon", "vertices": [[0, 0], [1], [0, 1]]}, "a rectangular list"),
        ({"kind": "fourier", "mean": [0, 0], "cos": [[1, 0]]}, "lists mean, cos and sin"),
        (
            {"kind": "fourier", "mean": [0, 0], "cos": [[1, 0]] * 65, "sin": [[0, 1]] * 65},
            "order at most 64",
        ),
        (
            {"kind": "fourier", "mean": [0, 0, 0], "cos": [[1, 0]], "sin": [[0, 1]]},
            r"Fourier stroke mean must be \[alpha1, alpha2\], got shape \(3,\)",
        ),
        ({"kind": "fourier", "mean": [0, 0], "cos": [], "sin": []}, "must both have shape"),
        ({"kind": "fourier", "mean": [0, 0], "cos": [1, 0], "sin": [0, 1]}, "got \\(2,\\)"),
    ],
)
def test_bad_stroke_records_are_refused_by_name(record, message):
    with pytest.raises(ValueError, match=message):
        strokes.from_record(record)


def test_good_records_give_their_strokes():
    """Records as a file holds them: the kinds are parsed strings, never the interned
    literals an identity test would match, and the largest sizes allowed."""
    text = '{"kind": "polygon", "vertices": [[1, 1], [1, -1], [-1, -1]]}'
    square = strokes.from_record(json.loads(text))
    np.testing.assert_array_equal(square.vertices, [[1, 1], [1, -1], [-1, -1]])
    ring = np.exp(2j * np.pi * np.arange(strokes.MAX_VERTICES) / strokes.MAX_VERTICES)
    vertices = np.c_[ring.real, ring.imag].tolist()
    big = strokes.from_record(json.loads(json.dumps({"kind": "polygon", "vertices": vertices})))
    assert len(big.vertices) == strokes.MAX_VERTICES
    order = [[0.5, 0.0]] * strokes.MAX_ORDER
    record = {"kind": "fourier", "mean": [0.1, 0.2], "cos": order, "sin": order}
    f = strokes.from_record(json.loads(json.dumps(record)))
    assert f.cos.shape == (64, 2)
    np.testing.assert_allclose(f.position(0.0), [0.1 + 32, 0.2])


def test_sampled_stroke_of_an_odd_number_of_points():
    """Five points of a regular pentagon: the spline passes through each at t = k/5."""
    t = np.arange(5) / 5
    points = np.c_[np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)]
    np.testing.assert_allclose(strokes.Sampled(points).position(t), points, atol=1e-15)


def test_ellipse_and_circle_default_to_clockwise_and_no_tilt():
    plain = strokes.ellipse((0, 0), (0.8, 0.3))
    np.testing.assert_allclose(plain.position([0, 0.25]), [[0.8, 0], [0, -0.3]], atol=1e-15)
    np.testing.assert_allclose(strokes.circle((0, 0), 1.0).position(0.25), [0, -1], atol=1e-15)


def test_square_ends_where_it_starts():
    """t = 1 is the end of the last edge (four vertices; the three-vertex test above cannot
    tell the last edge's index n − 1 from n ^ 1)."""
    square = strokes.purcell_square(0.5)
    np.testing.assert_allclose(
        square.position([0.0, 0.875, 1.0]), [[0.5, 0.5], [0, 0.5], [0.5, 0.5]]
    )
    np.testing.assert_allclose(square.velocity(1.0), [4, 0])


def test_strokes_are_read_only():
    for stroke in (
        strokes.purcell_square(1.0),
        strokes.circle((0, 0), 1.0),
        strokes.Sampled([[0, 0], [1, 0], [0, 1]]),
    ):
        with pytest.raises(dataclasses.FrozenInstanceError):
            stroke.breaks = np.array([0.0, 0.5, 1.0])
