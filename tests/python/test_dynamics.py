"""Dynamics from Python: shapes, identities and argument checking (the C++ suite holds the
oracle comparisons; here the bindings must pass numbers through unchanged)."""
import numpy as np
import pytest

import allmin


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


def random_state(model, rng):
    lo, hi = model.dof_range_lower, model.dof_range_upper
    q = lo + rng.random(model.nv) * (hi - lo)
    qd = rng.uniform(-2, 2, model.nv)
    return q, qd


def test_shapes_and_identities(model):
    rng = np.random.default_rng(1)
    q, qd = random_state(model, rng)
    M = model.mass_matrix(q)
    assert M.shape == (20, 20)
    np.testing.assert_array_equal(M, M.T)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    tau = rng.uniform(-50, 50, 20)
    qdd = model.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(model.inverse_dynamics(q, qd, qdd), tau, rtol=0, atol=1e-9)
    # M qdd + C = tau, assembled in numpy from the separate calls.
    np.testing.assert_allclose(M @ qdd + model.bias_forces(q, qd), tau, rtol=0, atol=1e-9)


def test_body_poses_energy_and_centre_of_mass(model):
    q = model.neutral_q()
    positions, rotations = model.body_poses(q)
    assert positions.shape == (15, 3) and rotations.shape == (15, 3, 3)
    names = model.body_names
    # Neutral posture: every frame parallel to the world, the head above the pelvis, the
    # feet below it, left and right mirrored.
    np.testing.assert_allclose(rotations, np.broadcast_to(np.eye(3), (15, 3, 3)), atol=1e-15)
    assert positions[names.index("head"), 2] > positions[names.index("pelvis"), 2]
    assert positions[names.index("foot_r"), 2] < positions[names.index("pelvis"), 2]
    np.testing.assert_allclose(positions[names.index("foot_r")] * [1, -1, 1],
                               positions[names.index("foot_l")], atol=1e-12)
    e = model.energy(q, np.zeros(20))
    assert e["kinetic"] == 0
    com = model.center_of_mass(q)
    assert e["potential"] == pytest.approx(model.total_mass * 9.81 * com[2], rel=1e-12)


def test_joint_limit_forces_sign(model):
    q = np.zeros(20)
    knee = model.dof_names.index("knee_r_flex_ext")
    q[knee] = model.dof_range_upper[knee] + 0.1  # 0.1 rad past full flexion
    f = model.joint_limit_forces(q, np.zeros(20))
    assert f[knee] == pytest.approx(-100 * 0.1)


def test_bad_arguments_raise_clear_errors(model):
    with pytest.raises(ValueError, match=r"q must be a 1-D array of 20 entries \(nq\), got shape \(19\)"):
        model.mass_matrix(np.zeros(19))
    q = np.zeros(20)
    q[3] = np.nan
    with pytest.raises(ValueError, match=r"q\[3\] is not finite"):
        model.mass_matrix(q)
    with pytest.raises(ValueError, match="tau must be"):
        model.forward_dynamics(np.zeros(20), np.zeros(20), np.zeros((20, 1)))
