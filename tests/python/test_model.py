"""The Python Model API: loading, names in model order, parameters, errors."""
import math

import numpy as np
import pytest

import allmin


def test_load_two_link_arm(data):
    m = allmin.Model.load(str(data / "good" / "two_link_arm.yaml"))
    assert (m.nbody, m.njoint, m.ndof, m.nmuscle) == (3, 2, 3, 2)
    assert m.body_names == ["torso", "upper_arm", "forearm"]
    assert m.dof_names == ["shoulder_abd_add", "shoulder_flex_ext", "elbow_flex_ext"]
    assert m.muscle_names == ["flexor", "extensor"]
    assert m.body_parent == [None, "torso", "upper_arm"]
    assert m.total_mass == pytest.approx(33.5)
    assert m.dof_range_lower.shape == m.dof_range_upper.shape == (3,)
    assert m.dof_range_lower[2] == pytest.approx(math.radians(-120))
    assert m.dof_range_upper[2] == pytest.approx(math.radians(10))
    assert m.body_com.shape == (3, 3)
    assert m.body_inertia.shape == (3, 3, 3)
    np.testing.assert_allclose(m.body_com[1], [0, 0, -0.15])
    assert m.muscle_parameters("extensor")["dW_des"] == 0.35
    assert m.muscle_parameters("flexor")["dW_des"] == 0.45
    assert m.muscle_spans("flexor") == ["elbow_flex_ext"]
    assert m.dof_limit_law[2] == "soft"
    assert (m.dof_limit_k[2], m.dof_limit_d[2]) == (15.0, 1.0)
    assert (m.dof_limit_lower[2], m.dof_limit_upper[2]) == (0.0, 0.0)
    assert m.activation["M_H"] == 11.3
    with pytest.raises(KeyError):
        m.muscle_parameters("nonexistent")


def test_model_error_has_location(data):
    with pytest.raises(allmin.ModelError) as info:
        allmin.Model.load(str(data / "bad" / "cycle.yaml"))
    error = info.value
    assert isinstance(error, ValueError)
    assert error.file.endswith("cycle.yaml")
    assert error.line == 49
    assert error.field == "joints[0].parent"
    assert "closes a cycle" in str(error)


def test_missing_file():
    with pytest.raises(allmin.ModelError, match="cannot open file"):
        allmin.Model.load("/nonexistent.yaml")


def test_bundled_model_default_path():
    m = allmin.Model.load()
    assert m.source_file == allmin.bundled_model_path()
    assert (m.nbody, m.njoint, m.ndof, m.nmuscle) == (15, 14, 20, 36)
    assert 75 <= m.total_mass <= 80
    assert len(m.dof_names) == len(set(m.dof_names)) == 20
