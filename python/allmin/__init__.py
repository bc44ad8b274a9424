"""allmin: simulator of the allmin musculoskeletal all-body model.

    >>> import allmin
    >>> model = allmin.Model.load()          # the bundled allmin model
    >>> model.ndof, model.dof_names[:2]

Muscles: ``model.muscle_lengths(q)``, ``model.moment_arms(q)`` (dL/dq, m/rad; dL/dq > 0 means
the muscle lengthens as q grows, and its generalized force is -dL/dq F),
``model.equilibrium_lce(q, a)`` and ``allmin.mtu_eval(model, name, l_ce, l_mtu, dl_mtu, a)``.

Stepping a simulation: ``sim = allmin.Simulation(model)``, ``sim.reset(sim.rest_state())``,
``sim.set_excitation("EF_r", 1.0)``, ``y = sim.step(0.01)`` (docs/simulation.md).

A scenario file: ``r = allmin.simulate("scenarios/braking.yaml")``, then ``r["time"]``,
``r["q/lumbar_flex_ext"]``, ``r["summary"]["points"]["head"]``.

Errors: a bad argument type (``None``, a foreign object) is a TypeError; a bad value (an
excitation outside [0, 1], a NaN or infinite time) a ValueError; a bad model or scenario file a
ModelError (with .file, .line, .column, .field); a missing one a MissingFileError, both a
ModelError and a FileNotFoundError.
"""
from ._allmin import (Data, IntegrationError, MissingFileError, Model, ModelError, Simulation,
                      bundled_model_path, mtu_equilibrium, mtu_eval, simulate, validate,
                      __version__)

__all__ = ["Data", "IntegrationError", "MissingFileError", "Model", "ModelError", "Simulation",
           "bundled_model_path", "mtu_equilibrium", "mtu_eval", "simulate", "validate",
           "__version__"]
