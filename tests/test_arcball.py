"""Tests for coursekit.arcball (Shoemake's arcball).

Oracles: the projection formulas written out per point, scipy Rotation for the rotations
(from_quat with scalar_first=True), and the geometry of the arc (angle between p0 and p1, the
axis p0 × p1, reflections).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from coursekit import quaternions as Q
from coursekit.arcball import Arcball, arcball_rotation, pixels_to_normalized, project_to_sphere


def sp(q):
    return Rotation.from_quat(np.asarray(q, dtype=float), scalar_first=True)


def assert_same_rotation(q1, q2, atol=1e-12):
    a = np.asarray(q1, float) / np.linalg.norm(q1, axis=-1, keepdims=True)
    b = np.asarray(q2, float) / np.linalg.norm(q2, axis=-1, keepdims=True)
    err = np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
    assert np.all(err <= atol), f"max quaternion distance {np.max(err):.3g} > {atol}"


def angle(u, v):
    return math.atan2(np.linalg.norm(np.cross(u, v)), np.dot(u, v))


screen = st.floats(-1.5, 1.5, allow_nan=False)
inside = st.tuples(st.floats(-0.99, 0.99), st.floats(-0.99, 0.99)).filter(lambda p: p[0] ** 2 + p[1] ** 2 < 0.98)
unit_vec = (
    st.tuples(*[st.floats(-1, 1)] * 3)
    .map(np.array)
    .filter(lambda v: np.linalg.norm(v) > 0.1)
    .map(lambda v: v / np.linalg.norm(v))
)


# ------------------------------------------------------------------------------------------------
# projection onto the sphere


def test_projection_known_points():
    np.testing.assert_allclose(project_to_sphere(0.0, 0.0), [0, 0, 1])
    np.testing.assert_allclose(project_to_sphere(0.6, 0.0), [0.6, 0, 0.8], atol=1e-15)
    np.testing.assert_allclose(project_to_sphere(0.0, -0.8), [0, -0.8, 0.6], atol=1e-15)
    np.testing.assert_allclose(project_to_sphere(1.0, 0.0), [1, 0, 0])
    np.testing.assert_allclose(project_to_sphere(3.0, 4.0), [0.6, 0.8, 0])
    np.testing.assert_allclose(project_to_sphere(-2.0, 0.0), [-1, 0, 0])


def test_projection_matches_the_two_formulas_pointwise(rng):
    x = rng.uniform(-2, 2, size=400)
    y = rng.uniform(-2, 2, size=400)
    got = project_to_sphere(x, y)
    for xi, yi, g in zip(x, y, got):
        d2 = xi * xi + yi * yi
        if d2 <= 1:
            want = [xi, yi, math.sqrt(1 - d2)]
        else:
            want = [xi / math.sqrt(d2), yi / math.sqrt(d2), 0.0]
        np.testing.assert_allclose(g, want, atol=1e-15)


@given(screen, screen)
def test_projection_is_on_the_unit_sphere_facing_the_viewer(x, y):
    p = project_to_sphere(x, y)
    assert math.isclose(np.linalg.norm(p), 1.0, rel_tol=1e-14)
    assert p[2] >= 0.0
    # it keeps the direction of (x, y) on the screen
    assert abs(p[0] * y - p[1] * x) <= 1e-15


def test_projection_is_continuous_at_the_rim():
    phi = np.linspace(0, 2 * np.pi, 37)
    for eps in (1e-6, 1e-9):
        inner = project_to_sphere((1 - eps) * np.cos(phi), (1 - eps) * np.sin(phi))
        outer = project_to_sphere((1 + eps) * np.cos(phi), (1 + eps) * np.sin(phi))
        gap = np.linalg.norm(inner - outer, axis=-1).max()
        assert gap < 3 * math.sqrt(2 * eps)  # z = √(1 − d²) ≈ √(2ε) just inside
    rim = project_to_sphere(np.cos(phi), np.sin(phi))
    np.testing.assert_allclose(rim[:, :2], np.stack([np.cos(phi), np.sin(phi)], -1), atol=1e-15)
    # cos² + sin² may round to just below 1, and z = √(1 − d²) magnifies that to ~1e-8
    assert np.all(rim[:, 2] < 3e-8)


def test_projection_broadcasts():
    x = np.linspace(-1, 1, 5)[:, None]
    y = np.linspace(-1, 1, 3)
    p = project_to_sphere(x, y)
    assert p.shape == (5, 3, 3)
    for i in range(5):
        for j in range(3):
            np.testing.assert_array_equal(p[i, j], project_to_sphere(x[i, 0], y[j]))
    assert project_to_sphere(0.1, 0.2).shape == (3,)


def test_projection_radius():
    np.testing.assert_allclose(project_to_sphere(0.3, 0.0, radius=0.5), [0.6, 0, 0.8], atol=1e-15)
    np.testing.assert_allclose(project_to_sphere(0.0, 0.9, radius=0.5), [0, 1, 0])


def test_projection_bad_inputs():
    with pytest.raises(TypeError, match="^x must be a number"):
        project_to_sphere("left", 0.0)
    with pytest.raises(ValueError, match="^y must be finite"):
        project_to_sphere(0.0, np.nan)
    with pytest.raises(ValueError, match=r"x \(2,\), y \(3,\)"):
        project_to_sphere(np.zeros(2), np.zeros(3))
    with pytest.raises(ValueError, match="^radius must be positive"):
        project_to_sphere(0.0, 0.0, radius=0.0)
    with pytest.raises(ValueError, match="^radius must be a single number"):
        project_to_sphere(0.0, 0.0, radius=[1.0, 2.0])


# ------------------------------------------------------------------------------------------------
# pixels


def test_pixels_to_normalized_uses_the_smaller_dimension():
    x, y = pixels_to_normalized(np.array([400, 400, 800, 0, 50]), np.array([300, 0, 300, 600, 300]), 800, 600)
    np.testing.assert_allclose(x, [0, 0, 4 / 3, -4 / 3, -7 / 6])
    np.testing.assert_allclose(y, [0, 1, 0, -1, 0])
    # a tall canvas: the width is the smaller dimension
    x, y = pixels_to_normalized(200, 0, 400, 1000)
    assert (float(x), float(y)) == (0.0, 2.5)


def test_pixels_bad_inputs():
    with pytest.raises(ValueError, match="^width must be positive"):
        pixels_to_normalized(0, 0, 0, 600)
    with pytest.raises(ValueError, match="^height must be positive"):
        pixels_to_normalized(0, 0, 800, -1)
    with pytest.raises(TypeError, match="^px must be a number"):
        pixels_to_normalized("10", 0, 800, 600)
    with pytest.raises(ValueError, match="^py must be finite"):
        pixels_to_normalized(0, np.inf, 800, 600)


# ------------------------------------------------------------------------------------------------
# arcball_rotation


def test_arcball_rotation_formula():
    p0 = np.array([0.0, 0.0, 1.0])
    p1 = np.array([math.sin(0.3), 0.0, math.cos(0.3)])
    q = arcball_rotation(p0, p1)
    np.testing.assert_allclose(q, [math.cos(0.3), 0, math.sin(0.3), 0], atol=1e-15)
    # rotation by 0.6 (twice the arc) about +y
    np.testing.assert_allclose(sp(q).as_rotvec(), [0, 0.6, 0], atol=1e-15)


@given(unit_vec, unit_vec)
def test_arcball_rotation_turns_by_twice_the_arc_about_p0_cross_p1(p0, p1):
    q = arcball_rotation(p0, p1)
    assert math.isclose(np.linalg.norm(q), 1.0, rel_tol=1e-13)
    phi = angle(p0, p1)
    assert math.isclose(sp(q).magnitude(), min(2 * phi, 2 * np.pi - 2 * phi), abs_tol=1e-9)
    n = np.cross(p0, p1)
    if np.linalg.norm(n) > 1e-6 and 1e-6 < phi < np.pi / 2 - 1e-6:
        rv = sp(q).as_rotvec()
        np.testing.assert_allclose(rv / np.linalg.norm(rv), n / np.linalg.norm(n), atol=1e-9)


@given(unit_vec, unit_vec)
def test_arcball_rotation_is_two_reflections(p0, p1):
    """Reflecting in the plane normal to p0, then in the plane normal to p1, is the rotation q."""

    def reflect(n, x):
        return x - 2 * np.dot(x, n) * n

    q = arcball_rotation(p0, p1)
    for x in np.eye(3):
        np.testing.assert_allclose(sp(q).apply(x), reflect(p1, reflect(p0, x)), atol=1e-12)


@given(unit_vec, unit_vec)
def test_arcball_rotation_moves_p0_along_the_great_circle_beyond_p1(p0, p1):
    """p0 goes to the point 2φ along the great circle through p0 and p1: the mirror of p0 in p1."""
    q = arcball_rotation(p0, p1)
    mirrored = 2 * np.dot(p0, p1) * p1 - p0
    np.testing.assert_allclose(sp(q).apply(p0), mirrored, atol=1e-12)


@given(unit_vec, unit_vec, unit_vec)
def test_arcball_rotations_chain(a, b, c):
    """q(B, C) q(A, B) = q(A, C): cutting a drag into pieces changes nothing."""
    np.testing.assert_allclose(
        Q.multiply(arcball_rotation(b, c), arcball_rotation(a, b)), arcball_rotation(a, c), atol=1e-12
    )


def test_arcball_rotation_normalizes_and_broadcasts(rng):
    p0 = rng.normal(size=(6, 3)) * 5
    p1 = rng.normal(size=(3,)) * 0.1
    q = arcball_rotation(p0, p1)
    assert q.shape == (6, 4)
    for i in range(6):
        u, v = p0[i] / np.linalg.norm(p0[i]), p1 / np.linalg.norm(p1)
        np.testing.assert_allclose(q[i], np.r_[np.dot(u, v), np.cross(u, v)], atol=1e-15)


def test_arcball_rotation_same_point_is_identity():
    np.testing.assert_allclose(arcball_rotation([0.0, 0.6, 0.8], [0.0, 0.6, 0.8]), [1, 0, 0, 0], atol=1e-15)


def test_arcball_rotation_bad_inputs():
    with pytest.raises(ValueError, match="^p0 has 1 zero vector"):
        arcball_rotation([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match="^p1 has 1 zero vector"):
        arcball_rotation([0.0, 0.0, 1.0], [[0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"^p1 must have shape \(\.\.\., 3\)"):
        arcball_rotation([0.0, 0.0, 1.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="^p0 must be finite"):
        arcball_rotation([np.nan, 0.0, 1.0], [0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"p0 \(2,\), p1 \(3,\)"):
        arcball_rotation(np.ones((2, 3)), np.ones((3, 3)))


# ------------------------------------------------------------------------------------------------
# the Arcball controller


def test_new_arcball_is_identity_and_idle():
    ball = Arcball()
    assert ball.orientation.tolist() == [1.0, 0.0, 0.0, 0.0]
    np.testing.assert_array_equal(ball.matrix, np.eye(4))
    assert ball.drag_arc is None
    assert ball.drag_angle == 0.0
    assert not ball.dragging


def test_drag_gives_q_drag_times_q_start():
    start = Q.from_axis_angle([1, 2, 3], 0.8)
    ball = Arcball(start)
    ball.press(0.1, 0.2)
    q = ball.drag(0.5, -0.3)
    p0, p1 = project_to_sphere(0.1, 0.2), project_to_sphere(0.5, -0.3)
    want = sp(np.r_[np.dot(p0, p1), np.cross(p0, p1)]) * sp(start)
    assert_same_rotation(q, want.as_quat(scalar_first=True), atol=1e-14)
    np.testing.assert_allclose(ball.orientation, q)
    np.testing.assert_allclose(ball.matrix[:3, :3], want.as_matrix(), atol=1e-14)


def test_drag_angle_is_twice_the_arc():
    ball = Arcball()
    ball.press(0.0, 0.0)
    ball.drag(math.sin(0.4), 0.0)  # the arc from (0, 0, 1) to (sin 0.4, 0, cos 0.4) has angle 0.4
    p0, p1 = ball.drag_arc
    np.testing.assert_allclose(p0, [0, 0, 1])
    np.testing.assert_allclose(p1, [math.sin(0.4), 0, math.cos(0.4)], atol=1e-15)
    assert math.isclose(ball.arc_angle, 0.4, rel_tol=1e-14)
    assert math.isclose(ball.drag_angle, 0.8, rel_tol=1e-14)
    assert math.isclose(sp(ball.orientation).magnitude(), 0.8, rel_tol=1e-13)
    # dragging right turns the front of the object to the right: about +y
    np.testing.assert_allclose(sp(ball.orientation).as_rotvec(), [0, 0.8, 0], atol=1e-14)


def test_press_starts_with_a_zero_arc():
    ball = Arcball()
    ball.press(0.3, 0.4)
    p0, p1 = ball.drag_arc
    np.testing.assert_array_equal(p0, p1)
    assert ball.drag_angle == 0.0
    assert ball.dragging


def test_intermediate_drag_events_do_not_matter(rng):
    path = rng.uniform(-1.3, 1.3, size=(40, 2))
    direct, wandering = Arcball(), Arcball()
    direct.press(0.2, -0.1)
    wandering.press(0.2, -0.1)
    for x, y in path:
        wandering.drag(x, y)
    wandering.drag(0.7, 0.5)
    direct.drag(0.7, 0.5)
    np.testing.assert_allclose(wandering.orientation, direct.orientation, atol=1e-15)


def test_cutting_a_drag_into_pieces_does_not_matter(rng):
    points = rng.uniform(-0.9, 0.9, size=(6, 2))
    pieces, whole = Arcball(), Arcball()
    for a, b in zip(points[:-1], points[1:]):
        pieces.press(*a)
        pieces.drag(*b)
        pieces.release()
    whole.press(*points[0])
    whole.drag(*points[-1])
    whole.release()
    assert_same_rotation(pieces.orientation, whole.orientation, atol=1e-13)


def test_two_drags_compose_as_a_product():
    ball = Arcball()
    ball.press(0.0, 0.0)
    q1 = ball.drag(0.5, 0.0)
    ball.release()
    ball.press(0.0, 0.3)
    ball.drag(-0.2, -0.4)
    ball.release()
    q2 = arcball_rotation(project_to_sphere(0.0, 0.3), project_to_sphere(-0.2, -0.4))
    assert_same_rotation(ball.orientation, (sp(q2) * sp(q1)).as_quat(scalar_first=True), atol=1e-14)


def test_release_keeps_the_orientation():
    ball = Arcball()
    ball.press(0.0, 0.0)
    q = ball.drag(0.3, 0.3)
    assert np.array_equal(ball.release(), q)
    assert not ball.dragging
    assert ball.drag_arc is None
    assert ball.drag_angle == 0.0
    np.testing.assert_array_equal(ball.orientation, q)
    ball.release()  # a stray mouse-up changes nothing
    np.testing.assert_array_equal(ball.orientation, q)


def test_press_while_dragging_keeps_the_rotation_so_far():
    ball = Arcball()
    ball.press(0.0, 0.0)
    q = ball.drag(0.4, 0.0)
    ball.press(0.1, 0.1)
    np.testing.assert_array_equal(ball.orientation, q)
    ball.drag(0.1, 0.1)
    np.testing.assert_allclose(ball.orientation, q, atol=1e-15)


def test_many_drags_stay_unit(rng):
    ball = Arcball()
    moves = rng.uniform(-1.2, 1.2, size=(3000, 2))
    for (x0, y0), (x1, y1) in zip(moves[:-1:2], moves[1::2]):
        ball.press(x0, y0)
        ball.drag(x1, y1)
        ball.release()
    assert abs(np.linalg.norm(ball.orientation) - 1.0) < 1e-14
    R = ball.matrix[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)


def test_pixel_events_match_normalized_events():
    a, b = Arcball(), Arcball()
    a.press_pixels(500, 200, 800, 600)  # (500 − 400)/300, (300 − 200)/300
    qa = a.drag_pixels(100, 450, 800, 600)
    b.press(1 / 3, 1 / 3)
    qb = b.drag(-1.0, -0.5)
    np.testing.assert_allclose(qa, qb, atol=1e-15)


def test_pixel_drag_up_turns_about_minus_x():
    """Screen y points down in pixels; dragging up tilts the top of the object away (about −x)."""
    ball = Arcball()
    ball.press_pixels(400, 300, 800, 600)
    ball.drag_pixels(400, 200, 800, 600)
    rv = sp(ball.orientation).as_rotvec()
    assert rv[0] < 0 and abs(rv[1]) < 1e-15 and abs(rv[2]) < 1e-15


def test_radius_changes_the_arc():
    small = Arcball(radius=0.5)
    small.press(0.0, 0.0)
    small.drag(0.25, 0.0)
    assert math.isclose(small.arc_angle, math.asin(0.5), rel_tol=1e-14)
    assert small.radius == 0.5


def test_reset():
    start = Q.from_axis_angle([0, 0, 1], 0.5)
    ball = Arcball(start)
    ball.press(0.0, 0.0)
    ball.drag(0.5, 0.5)
    ball.reset()
    np.testing.assert_allclose(ball.orientation, start)
    assert not ball.dragging
    ball.reset(2 * Q.from_axis_angle([1, 0, 0], 1.0))
    np.testing.assert_allclose(ball.orientation, Q.from_axis_angle([1, 0, 0], 1.0), atol=1e-15)


def test_initial_orientation_is_normalized_and_copied():
    q = np.array([2.0, 0.0, 0.0, 0.0])
    ball = Arcball(q)
    assert ball.orientation.tolist() == [1.0, 0.0, 0.0, 0.0]
    out = ball.orientation
    out[0] = 5.0
    assert ball.orientation[0] == 1.0


def test_repr_mentions_state():
    ball = Arcball()
    assert "idle" in repr(ball)
    ball.press(0.0, 0.0)
    assert "dragging" in repr(ball)


def test_drag_without_press_is_an_error():
    ball = Arcball()
    with pytest.raises(RuntimeError, match=r"press\(x, y\) first"):
        ball.drag(0.1, 0.2)
    ball.press(0.0, 0.0)
    ball.release()
    with pytest.raises(RuntimeError, match="press"):
        ball.drag(0.1, 0.2)


def test_arcball_bad_inputs():
    with pytest.raises(ValueError, match="^orientation has 1 zero quaternion"):
        Arcball([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^orientation must be a single quaternion of shape \(4,\)"):
        Arcball(np.tile([1.0, 0, 0, 0], (2, 1)))
    with pytest.raises(ValueError, match=r"^orientation must have shape \(\.\.\., 4\)"):
        Arcball([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="^radius must be positive"):
        Arcball(radius=-1.0)
    ball = Arcball()
    with pytest.raises(ValueError, match="^x must be a single number"):
        ball.press([0.1, 0.2], 0.0)
    with pytest.raises(ValueError, match="^y must be finite"):
        ball.press(0.0, np.nan)
    with pytest.raises(TypeError, match="^x must be a number"):
        ball.press("left", 0.0)
    ball.press(0.0, 0.0)
    with pytest.raises(ValueError, match="^y must be a single number"):
        ball.drag(0.0, [0.1, 0.2])
    with pytest.raises(ValueError, match="^width must be positive"):
        ball.drag_pixels(10, 10, 0, 600)
    with pytest.raises(ValueError, match="^orientation has 1 zero quaternion"):
        ball.reset([0, 0, 0, 0])
