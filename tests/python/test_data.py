"""allmin.Data: the workspace as zero-copy numpy views, one Data per Model reused by its methods,
and the Simulation's Data at its current state."""
import gc

import numpy as np
import pytest

import allmin


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


def posture(model, seed):
    assert model.nq == model.nv  # the bundled model: a fixed root
    return np.random.default_rng(seed).uniform(model.dof_range_lower, model.dof_range_upper)


def test_views_share_the_workspace_memory(model):
    d = model.data
    assert d is model.data  # one Data per Model
    a, b = d.muscle_length, model.data.muscle_length
    assert np.shares_memory(a, b)
    assert a.base is not None
    lce = d.muscle_lce
    lce[3] = 0.123  # an input written through one view is seen through another
    assert model.data.muscle_lce[3] == 0.123
    lce[3] = 0.0


def test_methods_compute_in_the_model_data(model):
    q = posture(model, 1)
    lengths = model.muscle_lengths(q)
    view = model.data.muscle_length
    np.testing.assert_array_equal(view, lengths)
    moment_arms = model.moment_arms(q)
    assert model.data.muscle_moment_arm.shape == (model.nmuscle, model.nv)
    np.testing.assert_array_equal(model.data.muscle_moment_arm, moment_arms)
    # the returned arrays are copies: a later call overwrites the view, not them
    q2 = posture(model, 2)
    lengths2 = model.muscle_lengths(q2)
    np.testing.assert_array_equal(view, lengths2)
    assert not np.array_equal(lengths, lengths2)
    assert not np.shares_memory(lengths, view)


def test_reused_data_gives_the_results_of_a_fresh_model(model):
    """The reused workspace carries nothing from one call to the next."""
    fresh = allmin.Model.load()
    q, qd = posture(model, 3), np.linspace(-1, 1, model.nv)
    model.forward_dynamics(posture(model, 4), -qd, np.ones(model.nv))
    model.muscle_generalized_forces(posture(model, 5), np.full(model.nmuscle, 100.0))
    np.testing.assert_array_equal(model.mass_matrix(q), fresh.mass_matrix(q))
    np.testing.assert_array_equal(model.bias_forces(q, qd), fresh.bias_forces(q, qd))
    np.testing.assert_array_equal(model.muscle_velocities(q, qd), fresh.muscle_velocities(q, qd))
    pos, rot = model.body_poses(q)
    np.testing.assert_array_equal(model.data.body_pose_p, pos)
    np.testing.assert_array_equal(model.data.body_pose_R, rot)


def test_matrix_and_record_layouts(model):
    q = posture(model, 6)
    M = model.mass_matrix(q)
    np.testing.assert_array_equal(model.data.mass_matrix, M)  # column-major Eigen storage
    assert model.data.mass_matrix[0, 1] == M[0, 1]
    assert model.data.body_applied_wrench.shape == (model.nbody, 6)
    assert model.data.path_point_active.dtype == np.bool_


def test_a_view_keeps_its_data_alive():
    m = allmin.Model.load()
    q = m.neutral_q()
    expected = m.muscle_lengths(q)
    view = m.data.muscle_length
    del m
    gc.collect()
    np.testing.assert_array_equal(view, expected)


def test_simulation_data_is_the_current_state():
    m = allmin.Model.load()
    sim = allmin.Simulation(m)
    sim.reset(sim.rest_state())
    sim.set_excitation("EF_r", 1.0)
    sim.step(0.01)
    d = sim.data
    np.testing.assert_array_equal(d.muscle_dlce, sim.muscle_dlce)
    np.testing.assert_array_equal(d.muscle_excitation, sim.applied_excitation)
    lce = sim.state[m.nq + m.nv: m.nq + m.nv + m.nmuscle]
    np.testing.assert_array_equal(d.muscle_lce, lce)


def test_model_arrays_are_read_only(model):
    with pytest.raises(ValueError):
        model.body_mass[0] = 1.0
    assert model.body_mass.sum() == pytest.approx(model.total_mass)
