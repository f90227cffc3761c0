"""Tests for coursekit.morph: implicit sphere and torus, the blend, grids, marching cubes and topology.

Oracles: parametric points of the sphere and torus, the formulas written out, linear interpolation of the
grid values along the grid edge each marching-cubes vertex lies on, exact volumes, and hand-built meshes
with known Euler characteristic.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from coursekit.morph import (
    blend,
    extract_isosurface,
    grid_points,
    morph_field,
    morph_surface,
    sample_grid,
    sphere,
    surface_topology,
    to_polydata,
    topology_change_time,
    torus,
)

RES = 33  # odd: the grid samples the centre; small: each extraction takes milliseconds


def signed_volume(vertices, faces):
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0


def sphere_points(rng, n, radius=1.0, center=(0, 0, 0)):
    d = rng.normal(size=(n, 3))
    return np.asarray(center) + radius * d / np.linalg.norm(d, axis=1, keepdims=True)


def torus_points(rng, n, R, r, center=(0, 0, 0)):
    a, b = rng.uniform(0, 2 * np.pi, (2, n))
    p = np.stack([(R + r * np.cos(a)) * np.cos(b), (R + r * np.cos(a)) * np.sin(b), r * np.sin(a)], axis=-1)
    return np.asarray(center) + p


# --------------------------------------------------------------------------------------------------
# the implicit functions


def test_sphere_is_zero_on_the_sphere_and_signed(rng):
    c = np.array([0.3, -1.0, 2.0])
    np.testing.assert_allclose(sphere(sphere_points(rng, 50, 1.7, c), 1.7, c), 0.0, atol=1e-12)
    assert sphere(c, 1.7, c) == pytest.approx(-1.7**2)
    assert sphere(c + [0, 0, 2.0], 1.7, c) == pytest.approx(4.0 - 1.7**2)
    assert sphere(np.zeros((4, 5, 3))).shape == (4, 5)


def test_torus_is_zero_on_the_torus_and_signed(rng):
    c = np.array([1.0, 2.0, -0.5])
    np.testing.assert_allclose(torus(torus_points(rng, 50, 1.2, 0.3, c), 1.2, 0.3, c), 0.0, atol=1e-12)
    assert torus(c + [1.2, 0, 0], 1.2, 0.3, c) == pytest.approx(-0.09)  # centre of the tube
    assert torus(c, 1.2, 0.3, c) == pytest.approx(1.2**2 - 0.09)  # the hole
    assert torus(c + [0, 0, 1.0], 1.2, 0.3, c) == pytest.approx(1.2**2 + 1.0 - 0.09)


def test_blend_endpoints_and_formula(rng):
    p = rng.uniform(-2, 2, (20, 3))
    f1, f2 = sphere(p), torus(p)
    np.testing.assert_array_equal(blend(f1, f2, 0.0), f1)
    np.testing.assert_array_equal(blend(f1, f2, 1.0), f2)
    np.testing.assert_allclose(blend(f1, f2, 0.25), 0.75 * f1 + 0.25 * f2)


def test_blend_of_callables_is_a_callable_field(rng):
    p = rng.uniform(-2, 2, (7, 3))
    g = blend(sphere, torus, 0.4)
    assert callable(g)
    np.testing.assert_allclose(g(p), 0.6 * sphere(p) + 0.4 * torus(p))


@given(st.floats(0, 1))
def test_morph_field_is_the_lecture_formula(t):
    p = np.array([[0.0, 0.0, 0.0], [0.5, -0.2, 0.3], [1.5, 1.0, -1.0], [0.0, 0.0, 2.0]])
    x, y, z = p.T
    r, R, rt = 1.0, 1.0, 0.4
    expected = (1 - t) * (x**2 + y**2 + z**2 - r**2) + t * ((np.sqrt(x**2 + y**2) - R) ** 2 + z**2 - rt**2)
    np.testing.assert_allclose(morph_field(p, t), expected, atol=1e-12)


@given(st.floats(0.05, 1.0))
def test_morph_surface_is_a_circle_of_revolution(t):
    # The derivation in the module docstring: f = (ρ − tR)² + z² − (t²R² − c), c = f(0, t).
    r, R, rt = 1.0, 1.0, 0.4
    c = -(1 - t) * r**2 + t * (R**2 - rt**2)
    s = np.sqrt(t**2 * R**2 - c)
    a = np.linspace(0, 2 * np.pi, 13)
    rho, z = t * R + s * np.cos(a), s * np.sin(a)
    keep = rho >= 0
    p = np.stack([rho[keep] * np.cos(1.0), rho[keep] * np.sin(1.0), z[keep]], axis=-1)
    np.testing.assert_allclose(morph_field(p, t), 0.0, atol=1e-12)


def test_topology_change_time_is_where_the_centre_changes_sign():
    ts = topology_change_time()
    assert ts == pytest.approx(1.0 / (1.0 + 1.0 - 0.16))
    assert morph_field([0.0, 0.0, 0.0], ts) == pytest.approx(0.0, abs=1e-14)
    assert morph_field([0.0, 0.0, 0.0], ts - 0.01) < 0 < morph_field([0.0, 0.0, 0.0], ts + 0.01)
    assert topology_change_time(2.0, 1.5, 0.5) == pytest.approx(4.0 / (4.0 + 2.25 - 0.25))


def test_extracted_topology_changes_at_the_predicted_time():
    ts = topology_change_time()
    genus = {}
    for t in (0.0, ts - 0.02, ts + 0.02, 1.0):
        genus[t] = surface_topology(*morph_surface(t, resolution=RES)).genus
    assert genus == {0.0: 0, ts - 0.02: 0, ts + 0.02: 1, 1.0: 1}


# --------------------------------------------------------------------------------------------------
# grids


def test_grid_points_layout():
    points, spacing, origin = grid_points([[-1, 1], [0, 2], [2, 5]], (3, 5, 4))
    assert points.shape == (3, 5, 4, 3)
    np.testing.assert_allclose(spacing, [1.0, 0.5, 1.0])
    np.testing.assert_allclose(origin, [-1, 0, 2])
    for idx in [(0, 0, 0), (2, 4, 3), (1, 3, 2)]:
        np.testing.assert_allclose(points[idx], origin + np.array(idx) * spacing)
    np.testing.assert_allclose(points[-1, -1, -1], [1, 2, 5])
    # pyvista's flat order gives the same grid
    np.testing.assert_allclose(grid_points([-1, 1, 0, 2, 2, 5], (3, 5, 4))[0], points)


def test_sample_grid_calls_the_field_on_the_grid_points():
    values, spacing, origin = sample_grid(sphere, [[-1, 1]] * 3, 5)
    points, _, _ = grid_points([[-1, 1]] * 3, 5)
    np.testing.assert_allclose(values, np.sum(points**2, axis=-1) - 1.0)
    np.testing.assert_allclose(spacing, 0.5)
    np.testing.assert_allclose(origin, -1.0)


# --------------------------------------------------------------------------------------------------
# marching cubes


def test_isosurface_vertices_lie_on_the_zero_set_of_the_grid():
    values, spacing, origin = sample_grid(lambda p: morph_field(p, 0.3), resolution=RES)
    verts, faces = extract_isosurface(values, spacing, origin)
    assert verts.dtype == np.float64 and faces.dtype == np.int64
    assert len(verts) > 100 and faces.min() >= 0 and faces.max() < len(verts)
    # Each marching-cubes vertex lies on a grid edge; interpolating the grid values linearly along
    # that edge gives the level (0) at the vertex.
    g = (verts - origin) / spacing
    on_line = np.abs(g - np.round(g)) < 1e-4
    assert np.all(on_line.sum(axis=1) >= 2)
    for v, gi, ok in zip(verts[::7], g[::7], on_line[::7]):
        axis = int(np.flatnonzero(~ok)[0]) if (~ok).any() else 0
        base = np.round(gi).astype(int)
        base[axis] = int(np.floor(gi[axis]))
        nxt = base.copy()
        nxt[axis] = min(base[axis] + 1, values.shape[axis] - 1)
        frac = gi[axis] - base[axis]
        interp = (1 - frac) * values[tuple(base)] + frac * values[tuple(nxt)]
        assert abs(interp) < 1e-5
    # ... and so near the true surface (linear interpolation of a quadratic: error O(h²)).
    h = float(spacing[0])
    assert np.abs(morph_field(verts, 0.3)).max() < h * h


def test_sphere_mesh_is_a_closed_genus_0_surface_with_outward_faces():
    values, spacing, origin = sample_grid(sphere, [[-1.5, 1.5]] * 3, RES)
    verts, faces = extract_isosurface(values, spacing, origin)
    topo = surface_topology(verts, faces)
    assert topo.closed and topo.euler_characteristic == 2 and topo.genus == 0 and topo.n_components == 1
    assert topo.n_vertices - topo.n_edges + topo.n_faces == 2
    np.testing.assert_allclose(np.linalg.norm(verts, axis=1), 1.0, atol=0.01)
    assert signed_volume(verts, faces) == pytest.approx(4.0 / 3.0 * np.pi, rel=0.02)  # > 0: faces point out


def test_torus_mesh_has_euler_characteristic_0():
    R, rt = 1.0, 0.4
    values, spacing, origin = sample_grid(lambda p: torus(p, R, rt), [[-1.6, 1.6], [-1.6, 1.6], [-0.6, 0.6]], (49, 49, 19))
    verts, faces = extract_isosurface(values, spacing, origin)
    topo = surface_topology(verts, faces)
    assert topo.closed and topo.euler_characteristic == 0 and topo.genus == 1 and topo.n_components == 1
    assert signed_volume(verts, faces) == pytest.approx(2 * np.pi**2 * R * rt**2, rel=0.03)


def test_two_separate_spheres_are_two_components():
    field = lambda p: np.minimum(sphere(p, 0.5, (-0.8, 0, 0)), sphere(p, 0.5, (0.8, 0, 0)))  # noqa: E731
    topo = surface_topology(*extract_isosurface(*sample_grid(field, [[-1.5, 1.5], [-0.75, 0.75], [-0.75, 0.75]], (41, 21, 21))))
    assert topo.n_components == 2 and topo.euler_characteristic == 4 and topo.genus == 0


def test_level_other_than_zero():
    values, spacing, origin = sample_grid(sphere, [[-1.5, 1.5]] * 3, RES)
    verts, _ = extract_isosurface(values, spacing, origin, level=-0.75)  # ‖x‖² = 0.25
    np.testing.assert_allclose(np.linalg.norm(verts, axis=1), 0.5, atol=0.01)


@pytest.mark.parametrize("offset", [5.0, -5.0])
def test_no_surface_gives_empty_arrays(offset):
    values = np.full((4, 5, 6), offset) + np.arange(6)[None, None, :] * np.sign(offset) * 0.1
    verts, faces = extract_isosurface(values, 0.1, (0, 0, 0))
    assert verts.shape == (0, 3) and faces.shape == (0, 3) and faces.dtype == np.int64
    topo = surface_topology(verts, faces)
    assert topo.n_faces == 0 and topo.n_components == 0


def test_constant_field_at_the_level_gives_empty_arrays():
    verts, faces = extract_isosurface(np.zeros((3, 3, 3)), 1.0, (0, 0, 0))
    assert verts.shape == (0, 3) and faces.shape == (0, 3)


def test_morph_surface_of_a_shifted_centre_is_shifted():
    c = np.array([2.0, -1.0, 0.5])
    v0, f0 = morph_surface(0.7, resolution=RES)
    v1, f1 = morph_surface(0.7, resolution=RES, center=c)
    assert len(v0) == len(v1) and len(f0) == len(f1)
    np.testing.assert_allclose(v1.mean(axis=0), v0.mean(axis=0) + c, atol=1e-4)


def test_to_polydata_keeps_the_mesh():
    verts, faces = morph_surface(0.0, resolution=17)
    mesh = to_polydata(verts, faces)
    assert mesh.n_points == len(verts) and mesh.n_cells == len(faces)
    np.testing.assert_array_equal(mesh.regular_faces, faces)


# --------------------------------------------------------------------------------------------------
# topology of hand-built meshes


def test_topology_of_a_tetrahedron_and_of_an_open_square():
    verts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    tet = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    topo = surface_topology(verts, tet)
    assert (topo.n_vertices, topo.n_edges, topo.n_faces) == (4, 6, 4)
    assert topo.euler_characteristic == 2 and topo.genus == 0 and topo.closed
    square = np.array([[0, 1, 2], [1, 3, 2]])
    open_topo = surface_topology(verts, square)
    assert open_topo.euler_characteristic == 1 and open_topo.n_boundary_edges == 4
    assert open_topo.genus is None and not open_topo.closed


def test_topology_counts_only_used_vertices_and_nonmanifold_edges():
    verts = np.zeros((10, 3))
    fan = np.array([[0, 1, 2], [0, 1, 3], [0, 1, 4]])  # three triangles on edge (0, 1)
    topo = surface_topology(verts, fan)
    assert topo.n_vertices == 5 and topo.n_nonmanifold_edges == 1 and topo.genus is None
    assert topo.n_components == 1


def test_components_of_a_long_chain_are_found():
    # A strip of 400 triangles: label propagation must run to convergence.
    n = 400
    faces = np.stack([np.arange(n), np.arange(n) + 1, np.arange(n) + 2], axis=1)
    faces = np.concatenate([faces, faces[:50] + n + 10])  # plus a second strip
    topo = surface_topology(np.zeros((2 * n + 100, 3)), faces)
    assert topo.n_components == 2


# --------------------------------------------------------------------------------------------------
# bad input


@pytest.mark.parametrize("t", [-0.1, 1.5, [0.2, 1.2]])
def test_blend_t_out_of_range(t):
    with pytest.raises(ValueError, match=r"t must lie in \[0, 1\]"):
        blend(np.zeros(2), np.ones(2), t)


def test_blend_mixed_arguments_is_a_type_error():
    with pytest.raises(TypeError, match="f1 and f2 must both be arrays"):
        blend(sphere, np.zeros(3), 0.5)


def test_blend_shapes_must_broadcast():
    with pytest.raises(ValueError, match=r"f1 \(2,\), f2 \(3,\)"):
        blend(np.zeros(2), np.zeros(3), 0.5)


def test_points_and_radii_are_checked():
    with pytest.raises(ValueError, match=r"points must have shape \(\.\.\., 3\)"):
        sphere(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="radius must be positive"):
        sphere(np.zeros(3), radius=-1.0)
    with pytest.raises(ValueError, match="minor_radius must be positive"):
        torus(np.zeros(3), 1.0, 0.0)
    with pytest.raises(ValueError, match=r"center must be a single point of shape \(3,\)"):
        torus(np.zeros(3), center=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="minor_radius must be smaller than major_radius"):
        topology_change_time(1.0, 0.5, 0.6)


def test_grid_arguments_are_checked():
    with pytest.raises(ValueError, match="bounds: the y range must have min < max"):
        grid_points([[0, 1], [1, 1], [0, 1]], 4)
    with pytest.raises(ValueError, match="bounds must be"):
        grid_points([[0, 1], [0, 1]], 4)
    with pytest.raises(ValueError, match="resolution must be at least 2"):
        grid_points([[0, 1]] * 3, 1)
    with pytest.raises(ValueError, match="resolution must be an integer"):
        grid_points([[0, 1]] * 3, 4.5)
    with pytest.raises(TypeError, match="field must be a callable"):
        sample_grid(np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match=r"field\(points\) must return one value per point"):
        sample_grid(lambda p: p, [[0, 1]] * 3, 3)


def test_extract_isosurface_arguments_are_checked():
    with pytest.raises(ValueError, match=r"values must be a 3D grid"):
        extract_isosurface(np.zeros((4, 4)), 1.0, (0, 0, 0))
    with pytest.raises(ValueError, match=r"values must be a 3D grid .* at least 2"):
        extract_isosurface(np.zeros((1, 4, 4)), 1.0, (0, 0, 0))
    with pytest.raises(ValueError, match="spacing must be one positive number or three"):
        extract_isosurface(np.zeros((3, 3, 3)), -1.0, (0, 0, 0))
    with pytest.raises(ValueError, match=r"origin must be a point of shape \(3,\)"):
        extract_isosurface(np.zeros((3, 3, 3)), 1.0, (0, 0))
    with pytest.raises(ValueError, match="values must be finite"):
        extract_isosurface(np.full((3, 3, 3), np.nan), 1.0, (0, 0, 0))
    with pytest.raises(ValueError, match="level must be a single number"):
        extract_isosurface(np.zeros((3, 3, 3)), 1.0, (0, 0, 0), level=[0, 1])


def test_surface_topology_arguments_are_checked():
    verts = np.zeros((3, 3))
    with pytest.raises(ValueError, match=r"faces must be an integer array of shape \(F, 3\)"):
        surface_topology(verts, np.zeros((2, 4), int))
    with pytest.raises(ValueError, match=r"faces must index vertices 0 … 2"):
        surface_topology(verts, np.array([[0, 1, 3]]))
    with pytest.raises(ValueError, match=r"vertices must have shape \(V, 3\)"):
        surface_topology(np.zeros((2, 3, 3)), np.array([[0, 1, 2]]))


def test_morph_surface_t_is_checked():
    with pytest.raises(ValueError, match=r"t must lie in \[0, 1\]"):
        morph_surface(1.2, resolution=5)
