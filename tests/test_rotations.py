"""Tests for coursekit.rotations.

Oracles: scipy.spatial.transform.Rotation (from_rotvec, from_euler), numpy (np.linalg.inv,
np.diag), explicit matrix products of the elementary rotations, and brute-force loops for every
batched function.
"""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from coursekit import rotations as rot
from coursekit.rotations import GimbalLockWarning

angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)


def block(M):
    """The 3×3 rotation block of 4×4 matrices."""
    return np.asarray(M)[..., :3, :3]


def assert_homogeneous_rotation(M):
    M = np.asarray(M)
    assert M.shape[-2:] == (4, 4)
    assert np.all(M[..., 3, :3] == 0) and np.all(M[..., :3, 3] == 0) and np.all(M[..., 3, 3] == 1)


def random_rigid(rng, n):
    T = np.zeros((n, 4, 4))
    T[:, :3, :3] = Rotation.random(n, random_state=int(rng.integers(1 << 30))).as_matrix()
    T[:, :3, 3] = rng.normal(size=(n, 3)) * 3
    T[:, 3, 3] = 1.0
    return T


# ------------------------------------------------------------------------------------------------
# elementary rotations


@pytest.mark.parametrize("fn, axis", [(rot.rot_x, 0), (rot.rot_y, 1), (rot.rot_z, 2)])
def test_axis_rotations_match_scipy(rng, fn, axis):
    theta = rng.uniform(-7, 7, size=50)
    M = fn(theta)
    assert M.shape == (50, 4, 4)
    assert_homogeneous_rotation(M)
    rotvec = np.zeros((50, 3))
    rotvec[:, axis] = theta
    np.testing.assert_allclose(block(M), Rotation.from_rotvec(rotvec).as_matrix(), atol=1e-14)
    np.testing.assert_allclose(block(M), Rotation.from_euler("xyz"[axis], theta[:, None]).as_matrix(), atol=1e-14)


@pytest.mark.parametrize("fn, image", [(rot.rot_x, [[1, 0, 0], [0, 0, 1], [0, -1, 0]]),
                                       (rot.rot_y, [[0, 0, -1], [0, 1, 0], [1, 0, 0]]),
                                       (rot.rot_z, [[0, 1, 0], [-1, 0, 0], [0, 0, 1]])])
def test_axis_rotations_quarter_turn_right_hand_rule(fn, image):
    # columns of R are the images of the basis vectors; image[k] is R e_k
    np.testing.assert_allclose(block(fn(np.pi / 2)).T, image, atol=1e-15)


@pytest.mark.parametrize("fn", [rot.rot_x, rot.rot_y, rot.rot_z])
def test_axis_rotations_batched_shapes_and_loop(rng, fn):
    theta = rng.uniform(-3, 3, size=(2, 3))
    M = fn(theta)
    assert M.shape == (2, 3, 4, 4)
    for idx in np.ndindex(2, 3):
        np.testing.assert_array_equal(M[idx], fn(theta[idx]))
    assert fn(0.5).shape == (4, 4)
    np.testing.assert_array_equal(fn(0), np.eye(4))


@given(angles, angles)
def test_axis_rotations_compose_by_adding_angles(a, b):
    for fn in (rot.rot_x, rot.rot_y, rot.rot_z):
        np.testing.assert_allclose(fn(a) @ fn(b), fn(a + b), atol=1e-13)


def test_rot_axis_matches_scipy(rng):
    axis = rng.normal(size=(100, 3)) * rng.uniform(0.01, 10, size=(100, 1))
    angle = rng.uniform(-7, 7, size=100)
    M = rot.rot_axis(axis, angle)
    assert_homogeneous_rotation(M)
    n = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    np.testing.assert_allclose(block(M), Rotation.from_rotvec(n * angle[:, None]).as_matrix(), atol=1e-13)


def test_rot_axis_coordinate_axes_match_rot_xyz(rng):
    theta = rng.uniform(-3, 3, size=10)
    for e, fn in zip(np.eye(3), (rot.rot_x, rot.rot_y, rot.rot_z)):
        np.testing.assert_allclose(rot.rot_axis(e, theta), fn(theta), atol=1e-15)


def test_rot_axis_broadcasts_like_a_loop(rng):
    axis = rng.normal(size=(4, 1, 3))
    angle = rng.uniform(-3, 3, size=5)
    M = rot.rot_axis(axis, angle)
    assert M.shape == (4, 5, 4, 4)
    for i in range(4):
        for j in range(5):
            np.testing.assert_allclose(M[i, j], rot.rot_axis(axis[i, 0], angle[j]), atol=0)
            n = axis[i, 0] / np.linalg.norm(axis[i, 0])
            np.testing.assert_allclose(block(M[i, j]), Rotation.from_rotvec(n * angle[j]).as_matrix(), atol=1e-14)


# ------------------------------------------------------------------------------------------------
# Euler angles: R = Rx(θ3) Rz(θ2) Rx(θ1)


def test_euler_to_matrix_matches_scipy_xzx(rng):
    a = rng.uniform(-np.pi, np.pi, size=(200, 3))
    M = rot.euler_to_matrix(a)
    assert_homogeneous_rotation(M)
    np.testing.assert_allclose(block(M), Rotation.from_euler("xzx", a).as_matrix(), atol=1e-14)


@given(angles, angles, angles)
def test_euler_to_matrix_is_twist_bend_twist(t1, t2, t3):
    want = rot.rot_x(t3) @ rot.rot_z(t2) @ rot.rot_x(t1)
    np.testing.assert_allclose(rot.euler_to_matrix([t1, t2, t3]), want, atol=1e-14)


def test_euler_to_matrix_batched_matches_loop(rng):
    a = rng.uniform(-4, 4, size=(3, 4, 3))
    M = rot.euler_to_matrix(a)
    assert M.shape == (3, 4, 4, 4)
    for idx in np.ndindex(3, 4):
        t1, t2, t3 = a[idx]
        np.testing.assert_allclose(M[idx], rot.rot_x(t3) @ rot.rot_z(t2) @ rot.rot_x(t1), atol=1e-14)


def test_euler_rest_pose_is_identity():
    np.testing.assert_array_equal(rot.euler_to_matrix([0.0, 0.0, 0.0]), np.eye(4))


def test_euler_bone_direction():
    # the canonical bone lies along +x: twists leave it alone, a bend by θ2 turns it in the xy plane
    tip = rot.euler_to_matrix([0.7, 0.4, -1.1]) @ np.array([1.0, 0, 0, 1])
    np.testing.assert_allclose(tip[:3], rot.rot_x(-1.1)[:3, :3] @ [math.cos(0.4), math.sin(0.4), 0], atol=1e-15)


def test_matrix_to_euler_round_trip(rng):
    a = rng.uniform(-np.pi, np.pi, size=(500, 3))
    R = rot.euler_to_matrix(a)
    back = rot.matrix_to_euler(R)
    np.testing.assert_allclose(rot.euler_to_matrix(back), R, atol=1e-13)
    assert np.all((back[:, 1] >= 0) & (back[:, 1] <= np.pi))


def test_matrix_to_euler_recovers_the_unique_angles(rng):
    """With θ2 ∈ (0, π) and θ1, θ3 ∈ (−π, π] the angles are unique, and they come back exactly."""
    a = np.column_stack([rng.uniform(-np.pi, np.pi, 300), rng.uniform(0.01, np.pi - 0.01, 300),
                         rng.uniform(-np.pi, np.pi, 300)])
    np.testing.assert_allclose(rot.matrix_to_euler(rot.euler_to_matrix(a)), a, atol=1e-12)


def test_matrix_to_euler_negative_bend_is_folded_into_the_range():
    # θ2 < 0 is the same rotation as (θ1 + π, −θ2, θ3 + π)
    a = np.array([0.3, -0.5, 0.2])
    back = rot.matrix_to_euler(rot.euler_to_matrix(a))
    np.testing.assert_allclose(back, [0.3 - np.pi, 0.5, 0.2 - np.pi], atol=1e-14)


def test_matrix_to_euler_of_scipy_matrices(rng):
    R = Rotation.random(200, random_state=21)
    back = rot.matrix_to_euler(R.as_matrix())  # 3×3 input
    np.testing.assert_allclose(block(rot.euler_to_matrix(back)), R.as_matrix(), atol=1e-13)


def test_matrix_to_euler_batched_matches_loop(rng):
    R = rot.euler_to_matrix(rng.uniform(-3, 3, size=(2, 5, 3)))
    back = rot.matrix_to_euler(R)
    assert back.shape == (2, 5, 3)
    for idx in np.ndindex(2, 5):
        np.testing.assert_array_equal(back[idx], rot.matrix_to_euler(R[idx]))


@given(angles, angles, angles)
def test_matrix_to_euler_round_trip_property(t1, t2, t3):
    R = rot.euler_to_matrix([t1, t2, t3])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        back = rot.matrix_to_euler(R)
    np.testing.assert_allclose(rot.euler_to_matrix(back), R, atol=1e-7)


def test_matrix_to_euler_range_excludes_minus_pi():
    """The docstring promises angles in (−π, π]; −π itself should come back as π.

    Fails with the current rotations.py: atan2 of a −0.0 (or a tiny negative) entry gives −π.
    """
    cases = [
        rot.euler_to_matrix([-np.pi, np.pi / 2, -np.pi]),
        np.array([[1.0, 0.0, 0.0], [0.0, -1.0, -0.0], [0.0, -0.0, -1.0]]),  # a half turn about x
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        for R in cases:
            back = rot.matrix_to_euler(R)
            assert np.all((back > -np.pi) & (back <= np.pi)), back


# ------------------------------------------------------------------------------------------------
# gimbal lock


@pytest.mark.parametrize("theta2", [0.0, np.pi])
def test_gimbal_lock_warns_zeroes_theta3_and_reproduces_the_matrix(rng, theta2):
    a = np.column_stack([rng.uniform(-3, 3, 20), np.full(20, theta2), rng.uniform(-3, 3, 20)])
    R = rot.euler_to_matrix(a)
    with pytest.warns(GimbalLockWarning, match="gimbal lock in 20"):
        back = rot.matrix_to_euler(R)
    assert np.all(back[:, 2] == 0.0)
    np.testing.assert_allclose(back[:, 1], theta2, atol=1e-15)
    np.testing.assert_allclose(rot.euler_to_matrix(back), R, atol=1e-13)
    # only θ1 + θ3 (θ2 = 0) or θ1 − θ3 (θ2 = π) is determined
    combined = a[:, 0] + a[:, 2] if theta2 == 0 else a[:, 0] - a[:, 2]
    np.testing.assert_allclose(np.cos(back[:, 0]), np.cos(combined), atol=1e-13)
    np.testing.assert_allclose(np.sin(back[:, 0]), np.sin(combined), atol=1e-13)


def test_rest_pose_is_gimbal_locked():
    with pytest.warns(GimbalLockWarning):
        back = rot.matrix_to_euler(np.eye(4))
    np.testing.assert_array_equal(back, [0.0, 0.0, 0.0])


def test_return_locked_gives_a_mask_and_no_warning(rng):
    a = rng.uniform(-3, 3, size=(6, 3))
    a[[1, 4], 1] = [0.0, np.pi]
    a[[0, 2, 3, 5], 1] = [0.5, 1e-3, np.pi - 1e-3, 2.0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        back, locked = rot.matrix_to_euler(rot.euler_to_matrix(a), return_locked=True)
    assert locked.tolist() == [False, True, False, False, True, False]
    assert back.shape == (6, 3)
    assert np.all(back[locked, 2] == 0.0)


def test_no_warning_without_gimbal_lock(rng):
    a = np.column_stack([rng.uniform(-3, 3, 10), rng.uniform(0.1, 3.0, 10), rng.uniform(-3, 3, 10)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rot.matrix_to_euler(rot.euler_to_matrix(a))


# ------------------------------------------------------------------------------------------------
# translation, scaling, rigid inverse, is_rotation


def test_translation(rng):
    v = rng.normal(size=(7, 3))
    T = rot.translation(v)
    assert T.shape == (7, 4, 4)
    for i in range(7):
        want = np.eye(4)
        want[:3, 3] = v[i]
        np.testing.assert_array_equal(T[i], want)
    p = rng.normal(size=3)
    np.testing.assert_allclose((T @ np.r_[p, 1.0])[:, :3], p + v, atol=1e-15)


def test_scaling():
    np.testing.assert_array_equal(rot.scaling(2.0), np.diag([2.0, 2.0, 2.0, 1.0]))
    np.testing.assert_array_equal(rot.scaling([1.0, 2.0, 3.0]), np.diag([1.0, 2.0, 3.0, 1.0]))
    s = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    S = rot.scaling(s)
    assert S.shape == (2, 4, 4)
    for i in range(2):
        np.testing.assert_array_equal(S[i], np.diag(np.r_[s[i], 1.0]))


def test_rigid_inverse_matches_numpy(rng):
    T = random_rigid(rng, 50)
    inv = rot.rigid_inverse(T)
    np.testing.assert_allclose(inv, np.linalg.inv(T), atol=1e-13)
    np.testing.assert_allclose(T @ inv, np.broadcast_to(np.eye(4), T.shape), atol=1e-13)
    for i in range(0, 50, 7):
        np.testing.assert_allclose(inv[i], np.linalg.inv(T[i]), atol=1e-13)


def test_rigid_inverse_of_composed_transforms(rng):
    T = rot.translation([1.0, -2.0, 0.5]) @ rot.euler_to_matrix([0.3, 1.1, -0.4])
    np.testing.assert_allclose(rot.rigid_inverse(T), np.linalg.inv(T), atol=1e-14)


def test_is_rotation():
    assert rot.is_rotation(rot.rot_axis([1, 2, 3], 0.4))
    assert rot.is_rotation(np.eye(3))
    assert not rot.is_rotation(rot.scaling(2.0))
    assert not rot.is_rotation(np.diag([1.0, 1.0, -1.0]))
    assert rot.is_rotation(np.stack([np.eye(3), 2 * np.eye(3)])).tolist() == [True, False]


# ------------------------------------------------------------------------------------------------
# bad inputs: the message names the argument


@pytest.mark.parametrize("fn", [rot.rot_x, rot.rot_y, rot.rot_z])
@pytest.mark.parametrize(
    "bad, error, text",
    [(np.nan, ValueError, "must be finite"), (np.inf, ValueError, "must be finite"),
     ("90", TypeError, "must be a number"), (None, TypeError, "must be a number"),
     ([1.0, [2.0]], ValueError, "must be a rectangular"), (1j, TypeError, "must be real")],
)
def test_axis_rotation_bad_theta(fn, bad, error, text):
    with pytest.raises(error, match=rf"^theta {text}"):
        fn(bad)


@pytest.mark.parametrize(
    "bad, error, text",
    [([0.1, 0.2], ValueError, r"must have shape \(\.\.\., 3\)"), (np.ones((2, 4)), ValueError, "must have shape"),
     (0.5, ValueError, "must have shape"), ([0.1, np.nan, 0.2], ValueError, "must be finite"),
     ([0.1, np.inf, 0.2], ValueError, "must be finite"), ("abc", TypeError, "must be a number"),
     (["a", "b", "c"], TypeError, "must hold numbers")],
)
def test_euler_to_matrix_bad_angles(bad, error, text):
    with pytest.raises(error, match=rf"^angles {text}"):
        rot.euler_to_matrix(bad)


@pytest.mark.parametrize(
    "bad, text",
    [(2.0 * np.eye(3), "R must be a rotation"), (np.diag([1.0, -1.0, 1.0]), "R must be a rotation"),
     (np.ones((3, 3)), "R must be a rotation"), (np.eye(2), r"R must have shape \(\.\.\., 3, 3\) or \(\.\.\., 4, 4\)"),
     (np.ones(3), "R must have shape"), (np.full((3, 3), np.nan), "R must be finite")],
)
def test_matrix_to_euler_bad_R(bad, text):
    with pytest.raises(ValueError, match=text):
        rot.matrix_to_euler(bad)


def test_matrix_to_euler_names_the_number_of_bad_matrices():
    with pytest.raises(ValueError, match="2 of the matrices"):
        rot.matrix_to_euler(np.stack([np.eye(3), 2 * np.eye(3), np.eye(3), np.zeros((3, 3))]))


def test_rot_axis_bad_inputs():
    with pytest.raises(ValueError, match="^axis must be a nonzero vector"):
        rot.rot_axis([0.0, 0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match=r"^axis must have shape \(\.\.\., 3\)"):
        rot.rot_axis([1.0, 0.0], 1.0)
    with pytest.raises(ValueError, match="^axis must be finite"):
        rot.rot_axis([1.0, np.nan, 0.0], 1.0)
    with pytest.raises(ValueError, match="^angle must be finite"):
        rot.rot_axis([1.0, 0.0, 0.0], np.inf)
    with pytest.raises(TypeError, match="^angle must be a number"):
        rot.rot_axis([1.0, 0.0, 0.0], "90")


def test_rot_axis_batch_mismatch_names_the_arguments():
    """Fails with the current rotations.py: rot_axis calls np.broadcast_shapes directly, so the
    error is numpy's "shape mismatch ... arg 0 ... arg 1" without the names axis and angle."""
    with pytest.raises(ValueError, match="axis.*angle"):
        rot.rot_axis(np.ones((2, 3)), np.ones(3))


def test_translation_bad_inputs():
    with pytest.raises(ValueError, match=r"^v must have shape \(\.\.\., 3\)"):
        rot.translation([1.0, 2.0])
    with pytest.raises(ValueError, match="^v must be finite"):
        rot.translation([1.0, np.nan, 2.0])
    with pytest.raises(TypeError, match="^v must be a number"):
        rot.translation("xyz")


def test_scaling_bad_inputs():
    with pytest.raises(ValueError, match=r"^s must be a scalar \(uniform scale\) or have shape \(\.\.\., 3\)"):
        rot.scaling([1.0, 2.0])
    with pytest.raises(ValueError, match="^s must be finite"):
        rot.scaling(np.inf)
    with pytest.raises(TypeError, match="^s must be a number"):
        rot.scaling("2")


def test_rigid_inverse_bad_inputs():
    with pytest.raises(ValueError, match=r"^T must have shape \(\.\.\., 4, 4\)"):
        rot.rigid_inverse(np.eye(3))
    with pytest.raises(ValueError, match="^T must be finite"):
        rot.rigid_inverse(np.full((4, 4), np.nan))
    with pytest.raises(TypeError, match="^T must be a number"):
        rot.rigid_inverse("identity")


def test_is_rotation_bad_inputs():
    with pytest.raises(ValueError, match="^R must have shape"):
        rot.is_rotation(np.eye(2))
