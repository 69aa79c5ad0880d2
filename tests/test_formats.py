"""model/formats.py: the results files' writers and readers, and each refusal by name."""

import json

import numpy as np
import pytest

from swimgeom.derivation.parameters import canonical
from swimgeom.model import formats
from swimgeom.model.coordinates import OptimizedCoordinates
from swimgeom.model.fields import Grid

N = 5


def coordinates_file(path, regime="low_re", params=None, shape=(N, N), parameters=None):
    """An optimized-coordinates file as `swimgeom optimize` writes it, β chosen at random."""
    rng = np.random.default_rng(1)
    formats.save_npz(
        path,
        alpha=np.linspace(-1.5, 1.5, N),
        beta_x=rng.normal(size=shape),
        beta_y=rng.normal(size=(N, N)),
        beta_theta=rng.normal(size=(N, N)),
        regime=np.array(regime),
        parameters=np.array(
            parameters or json.dumps(canonical(regime, **(params or {})), sort_keys=True)
        ),
    )
    return path


def test_npz_round_trip_is_exact_and_leaves_no_temporary(tmp_path):
    arrays = {"a": np.arange(6.0).reshape(2, 3), "b": np.array("text"), "c": np.int64(3)}
    path = tmp_path / "x.npz"
    formats.save_npz(path, **arrays)
    back = formats.read_npz(path, ("a", "b", "c"), "a test file")
    for k, v in arrays.items():
        np.testing.assert_array_equal(back[k], v)
        assert back[k].dtype == np.asarray(v).dtype
    assert [p.name for p in tmp_path.iterdir() if p.is_file()] == ["x.npz"]


def test_npz_writer_refuses_what_would_need_a_pickle(tmp_path):
    path = tmp_path / "x.npz"
    with pytest.raises(ValueError, match="'b' holds Python objects, which would be pickled"):
        formats.save_npz(path, a=np.zeros(2), b=np.array([{"x": 1}], dtype=object))
    assert not path.exists()


@pytest.mark.parametrize(
    "content, message",
    [
        (None, r"x.npz: no such file \(expected a test file\)"),
        (b"", "x.npz is not a test file: truncated or not an .npz archive"),
        (b"PK\x03\x04 not a zip", "truncated or not an .npz archive"),
    ],
)
def test_npz_reader_names_an_unreadable_file(tmp_path, content, message):
    path = tmp_path / "x.npz"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(ValueError, match=message):
        formats.read_npz(path, ("a",), "a test file")


def test_npz_reader_never_unpickles(tmp_path):
    path = tmp_path / "x.npz"
    np.savez(path, a=np.array([{"x": 1}], dtype=object))  # numpy's own writer pickles it
    with pytest.raises(ValueError, match="x.npz is not a test file"):
        formats.read_npz(path, ("a",), "a test file")


def test_npz_reader_names_the_missing_keys_and_a_truncated_archive(tmp_path):
    path = tmp_path / "x.npz"
    formats.save_npz(path, a=np.zeros(3), b=np.ones(3))
    with pytest.raises(ValueError, match="x.npz is not a test file: it has no c, d$"):
        formats.read_npz(path, ("a", "c", "b", "d"), "a test file")
    path.write_bytes(path.read_bytes()[:-20])
    with pytest.raises(ValueError, match="truncated or not an .npz archive"):
        formats.read_npz(path, ("a",), "a test file")


def test_coordinates_read_back_with_what_they_were_made_for(tmp_path):
    path = coordinates_file(tmp_path / "c.npz", "high_re", {"aspect_ratio": 8})
    regime, params, coords = formats.read_coordinates(path)
    assert regime == "high_re" and params == canonical("high_re", aspect_ratio=8)
    assert (coords.grid.points, coords.grid.half_width) == (N, 1.5)
    raw = np.load(path)
    for k in ("beta_x", "beta_y", "beta_theta"):
        np.testing.assert_array_equal(getattr(coords, k), raw[k])
    again = formats.load_coordinates(path, "high_re", {"aspect_ratio": 8.0})
    np.testing.assert_array_equal(again.beta_theta, coords.beta_theta)


def test_coordinates_writer_and_reader_agree(tmp_path):
    rng = np.random.default_rng(2)
    made = OptimizedCoordinates(Grid(N, 1.2), *rng.normal(size=(3, N, N)))
    com, mean = rng.normal(size=(N, N, 2)), rng.normal(size=(N, N))
    path = tmp_path / "c.npz"
    formats.write_coordinates(path, "high_re", {"aspect_ratio": 9}, made, com, mean, {"rms": 0.5})
    regime, params, coords = formats.read_coordinates(path)
    assert regime == "high_re" and params == canonical("high_re", aspect_ratio=9)
    assert (coords.grid.points, coords.grid.half_width) == (N, 1.2)
    for k in ("beta_x", "beta_y", "beta_theta"):
        np.testing.assert_array_equal(getattr(coords, k), getattr(made, k))
    raw = np.load(path)
    np.testing.assert_array_equal(raw["centre_of_mass"], com)
    np.testing.assert_array_equal(raw["mean_orientation"], mean)
    assert json.loads(str(raw["check"])) == {"rms": 0.5}


@pytest.mark.parametrize(
    "regime, params",
    [("low_re", {"aspect_ratio": 8}), ("high_re", {}), ("high_re", {"aspect_ratio": 9})],
)
def test_coordinates_of_another_swimmer_are_refused(tmp_path, regime, params):
    path = coordinates_file(tmp_path / "c.npz", "high_re", {"aspect_ratio": 8})
    with pytest.raises(ValueError, match="was made for high_re with .*rerun the optimize step"):
        formats.load_coordinates(path, regime, params)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"shape": (N, N + 1)}, "β arrays are not 5×5"),
        ({"shape": (N - 1, N)}, "β arrays are not 5×5"),
        ({"parameters": "{not json"}, "is not a valid optimized-coordinates file: Expecting"),
        ({"parameters": '{"speed": 1}'}, "is not a valid optimized-coordinates file: .*speed"),
        # an unknown regime once escaped as a bare KeyError
        ({"regime": "mid_re", "parameters": "{}"}, "optimized-coordinates file: .*mid_re"),
    ],
)
def test_bad_coordinates_files_are_refused_by_name(tmp_path, kwargs, message):
    path = coordinates_file(tmp_path / "c.npz", **kwargs)
    with pytest.raises(ValueError, match=message):
        formats.read_coordinates(path)
