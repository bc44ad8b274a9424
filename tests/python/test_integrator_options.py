"""Every IntegratorSettings field is settable from allmin.Simulation and reaches the integrator:
read back from the integrator's own settings, and seen in what the integrator does."""
import numpy as np
import pytest

import allmin


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


def run(model, duration=0.05, **options):
    sim = allmin.Simulation(model, **options)
    sim.reset(sim.rest_state())
    sim.set_excitation("EF_r", 1.0)
    sim.advance_to(duration)
    return sim


def test_every_option_reaches_the_integrator(model):
    n = allmin.Simulation(model).rest_state().size
    atol = np.full(n, 1e-7)
    given = {"integrator": "cvode_bdf", "rtol": 2e-5, "atol": 3e-7, "fixed_step": 2e-4,
             "max_step": 0.004, "max_steps": 12345, "max_order": 2, "jacobian_interval": 7,
             "jacobian": "difference_quotient", "linear_solver": "dense"}
    settings = allmin.Simulation(model, atol_per_state=atol, **given).integrator_settings
    for key, value in given.items():
        assert settings[key] == value, key
    assert settings["atol_per_state"] == list(atol)
    erk = allmin.Simulation(model, integrator="arkode_erk").integrator_settings
    assert erk["integrator"] == "arkode_erk"


def test_max_steps_bounds_the_steps_per_advance(model):
    with pytest.raises(allmin.IntegrationError):
        run(model, max_steps=3)
    assert run(model, max_steps=100000).stats["steps"] > 3


def test_max_order_and_jacobian_interval_change_the_integration(model):
    default = run(model).stats
    order1 = run(model, max_order=1).stats
    assert order1["steps"] > default["steps"]  # first-order BDF needs smaller steps
    every_step = run(model, jacobian_interval=1).stats
    assert every_step["jacobian_evaluations"] > default["jacobian_evaluations"]


def test_max_step_limits_the_step(model):
    assert run(model, max_step=1e-4, duration=0.01).stats["steps"] >= 100


def test_option_errors(model):
    for options, message in [({"max_steps": 0}, "max_steps"), ({"max_order": 6}, "max_order"),
                             ({"jacobian_interval": -1}, "jacobian_interval"),
                             ({"integrator": "arkode_erk", "max_order": 2}, "cvode_bdf"),
                             ({"jacobian": "exact"}, "jacobian"),
                             ({"linear_solver": "lu"}, "linear_solver"),
                             ({"atol_per_state": [1e-8]}, "atol_per_state"),
                             ({"integrator": "euler"}, "'cvode_bdf', 'arkode_erk', 'fixed_step'")]:
        with pytest.raises(ValueError, match=message):
            allmin.Simulation(model, **options)
