"""d_qr, d_orth, d_euclid against Table 4 of Wu et al. (2015) and in their vectorised forms."""

import itertools

import numpy as np
import pytest

import plucker


def cube_edges():
    """The 12 edges of the unit cube centred at the origin (Wu et al. 2015, Fig. 3)."""
    edges = []
    for axis in range(3):
        for a, b in itertools.product((-0.5, 0.5), repeat=2):
            point = np.zeros(3)
            point[(axis + 1) % 3], point[(axis + 2) % 3] = a, b
            direction = np.zeros(3)
            direction[axis] = 1.0
            edges.append(plucker.PluckerLine.from_point_direction(point, direction).normalized())
    return edges


def relation(a, b):
    """Table 4's classes from the geometry: P-I parallel edges of one face, P-II parallel diagonal-opposite
    edges, O-I orthogonal edges that meet, O-II orthogonal skew edges."""
    parallel = abs(np.dot(a.unit_direction, b.unit_direction)) > 0.5
    distance = plucker.line_distance(a, b)
    if parallel:
        return "P-I" if distance < 1.2 else "P-II"
    return "O-I" if distance < 1e-9 else "O-II"


# Table 4 of Wu et al. (2015), two decimals as printed: (d_E, d_o, d_QR) per class.
TABLE_4 = {"P-I": (0.82, 1.57, 0.84), "P-II": (1.15, 3.14, 1.23), "O-I": (1.29, 1.57, 1.40), "O-II": (1.29, 2.09, 1.55)}


def test_table_4_cube_edges():
    edges = cube_edges()
    counts = dict.fromkeys(TABLE_4, 0)
    for a, b in itertools.combinations(edges, 2):
        r = relation(a, b)
        counts[r] += 1
        expected = TABLE_4[r]
        assert plucker.d_euclid(a, b) == pytest.approx(expected[0], abs=0.005)
        assert plucker.d_orth(a, b) == pytest.approx(expected[1], abs=0.005)
        assert plucker.d_qr(a, b) == pytest.approx(expected[2], abs=0.005)
    assert counts == {"P-I": 12, "P-II": 6, "O-I": 24, "O-II": 24}


@pytest.mark.parametrize("metric", [plucker.d_qr, plucker.d_orth, plucker.d_euclid, plucker.line_angle, plucker.line_distance])
def test_vectorised_equals_scalar_and_is_sign_and_scale_invariant(metric):
    edges = cube_edges()
    a = np.array([e.coords for e in edges])
    b = np.roll(a, 1, axis=0)
    values = metric(a, b)
    assert values.shape == (12,)
    for i in range(12):
        assert values[i] == metric(edges[i], edges[(i - 1) % 12])
    np.testing.assert_allclose(metric(a, -2.5 * b), values, atol=1e-12)
    broadcast = metric(a[0], b)
    assert broadcast[3] == metric(edges[0], edges[2])
    assert isinstance(metric(a[0], b[0]), float)


def test_bad_lines_raise_with_their_row():
    a = np.array([e.coords for e in cube_edges()])
    b = a.copy()
    b[5] = np.nan
    with pytest.raises(ValueError, match=r"b\[5\]: coordinates are not finite"):
        plucker.d_qr(a, b)
    b[5] = 0.0
    with pytest.raises(ValueError, match=r"b\[5\]: all six coordinates are zero"):
        plucker.d_orth(a, b)
    with pytest.raises(ValueError, match="same number of lines"):
        plucker.d_euclid(a, b[:4])
    with pytest.raises(ValueError, match=r"a: expected shape \(6,\) or \(N, 6\), got \(12, 5\)"):
        plucker.d_qr(a[:, :5], b)
