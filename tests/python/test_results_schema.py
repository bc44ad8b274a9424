"""allmin's results columns from the one C++ schema (scenario/results_schema.hpp): the names a
run writes, grouped, and the prefixes allmin.plot uses instead of its own spellings."""
import pathlib

import pytest

import allmin
from allmin import _allmin

SCENARIOS = pathlib.Path(__file__).parents[2] / "scenarios"


def test_schema_of_a_scenario_is_its_run_s_columns():
    arm = str(SCENARIOS / "arm-flexion.yaml")
    r = allmin.simulate(arm)
    assert [c for c in r if c not in ("summary", "paths")] == _allmin.results_schema(arm)["columns"]
    assert "u" not in _allmin.results_schema(arm)["groups"]  # no controllers
    schema = _allmin.results_schema(str(SCENARIOS / "braking.yaml"))
    groups = schema["groups"]
    assert list(groups)[:3] == ["time", "q", "qd"]
    assert sum(len(v) for v in groups.values()) == len(schema["columns"])
    assert all(c.startswith("contact/") for c in groups["contact"])
    assert groups["energy"] == ["energy/kinetic", "energy/potential"]
    assert groups["u"] == ["u/" + c[len("a/"):] for c in groups["a"]]  # braking has controllers


def test_schema_of_a_model_and_options():
    model = allmin.Model.load()
    plain = _allmin.results_schema(model)
    assert plain["groups"]["a"] == ["a/" + m for m in model.muscle_names]
    assert plain["path_columns"] == []
    full = _allmin.results_schema(model, controls=True, pairs=["heel-floor"], points=["head"],
                                  paths=True)
    assert full["groups"]["u"] == ["u/" + m for m in model.muscle_names]
    assert full["groups"]["contact"] == ["contact/heel-floor/" + c for c in ("fx", "fy", "fz", "fn")]
    assert full["groups"]["point"] == ["point/head." + c for c in "xyz"]
    assert full["path_columns"][0] == "time" and full["path_columns"][1].startswith("path/")


def test_prefixes_and_groups():
    assert _allmin.column_prefix("f") == "f/"
    assert _allmin.column_group("contact/heel-floor/fn") == "contact"
    assert _allmin.column_group("nothing") == ""
    assert "energy" in _allmin.column_group_names()
    with pytest.raises(ValueError):
        _allmin.column_prefix("nope")
