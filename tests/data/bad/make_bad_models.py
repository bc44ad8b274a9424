#!/usr/bin/env python3
"""Writes one broken variant of tests/data/good/two_link_arm.yaml per class of model-file error.

Each output file starts with two comment lines that the tests read:
  # expect: <text the error message must contain>
  # line: <line the error must name>   (the line of the edit, found here, not by the loader)
Run from anywhere: python3 tests/data/bad/make_bad_models.py
"""
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
BASE = (HERE.parent / "good" / "two_link_arm.yaml").read_text()

# name: (old text, new text, expected message part, text whose line the error names
#        (default: first line of the new text))
CASES = {
    "unknown_key": ("    mass: 2\n", "    mas: 2\n", "unknown key 'mas' (did you mean 'mass'?)", None),
    "unknown_top_key": ("gravity:", "gravitation: [0, 0, -9.81]\ngravity:",
                        "unknown key 'gravitation'", None),
    "duplicate_key": ("    mass: 2\n", "    mass: 2\n    mass: 3\n", "duplicate key 'mass'", "    mass: 3"),
    "missing_mass": ("    mass: 1.5\n", "", "bodies[2].mass: missing required field", "  - name: forearm"),
    "missing_units": ("units: {length: m, mass: kg, time: s, force: N, angle: deg}\n", "",
                      "units: missing required field", "format:"),
    "wrong_type_mass": ("    mass: 2\n", "    mass: heavy\n", "expected a number, got 'heavy'", None),
    "wrong_type_list": ("    location: [0, -0.2, 0.45]\n", "    location: 0.45\n",
                        "expected a list of 3 numbers", None),
    "number_with_unit": ("    mass: 2\n", "    mass: 2 kg\n", "units are set once", None),
    "wrong_unit": ("length: m,", "length: mm,", "unknown value 'mm' (expected one of: m)", None),
    "wrong_angle_unit": ("angle: deg}", "angle: degrees}", "unknown value 'degrees'", "units:"),
    "nan_mass": ("    mass: 2\n", "    mass: .nan\n", "must be finite", None),
    "inf_length": ("r_x: 0.04, r_y: 0.04, h_z: 0.3", "r_x: 0.04, r_y: 0.04, h_z: .inf",
                   "must be finite", None),
    "negative_mass": ("    mass: 2\n", "    mass: -2\n", "mass: must be positive, got -2", None),
    "zero_mass": ("    mass: 2\n", "    mass: 0\n", "mass: must be positive", None),
    "negative_length": ("    d1: 0.15\n", "    d1: -0.15\n", "d1: must not be negative", None),
    "negative_radius": ("r_x: 0.03, r_y: 0.03, h_z: 0.28", "r_x: -0.03, r_y: 0.03, h_z: 0.28",
                        "r_x: must be positive", None),
    "inertia_not_positive_definite": ("Ixx: 0.01, Iyy: 0.01, Izz: 0.001, Ixy: 0",
                                      "Ixx: 0.01, Iyy: 0.01, Izz: 0.001, Ixy: 0.02",
                                      "inertia is not positive definite", None),
    "inertia_triangle": ("Ixx: 0.01, Iyy: 0.01, Izz: 0.001,", "Ixx: 0.01, Iyy: 0.001, Izz: 0.001,",
                         "triangle inequality", None),
    "unknown_parent_body": ("    parent: upper_arm\n", "    parent: upper_armm\n",
                            "unknown body 'upper_armm'", None),
    "duplicate_body": ("  - name: forearm\n", "  - name: upper_arm\n",
                       "duplicate body name 'upper_arm' (first defined at line", None),
    "duplicate_joint": ("  - name: elbow\n", "  - name: shoulder\n", "duplicate joint name 'shoulder'", None),
    "duplicate_dof": ("{name: elbow_flex_ext, axis", "{name: shoulder_flex_ext, axis",
                      "duplicate DoF name 'shoulder_flex_ext'", None),
    "duplicate_muscle": ("  - name: extensor\n", "  - name: flexor\n", "duplicate muscle name 'flexor'", None),
    "unknown_dof": ("    spans: [elbow_flex_ext]\n    F_max: 1550", "    spans: [elbow_flexion]\n    F_max: 1550",
                    "unknown DoF 'elbow_flexion'", None),
    "two_parents": ("    parent: upper_arm\n    child: forearm\n", "    parent: torso\n    child: upper_arm\n",
                    "body 'upper_arm' has two parents", "    child: upper_arm\n    dofs:\n      - {name: elbow"),
    "cycle": ("    parent: torso\n    child: upper_arm\n", "    parent: forearm\n    child: upper_arm\n",
              "closes a cycle", None),
    "root_as_child": ("    child: forearm\n", "    child: torso\n", "is the root", None),
    "range_reversed": ("range: [-120, 10]", "range: [10, -120]", "range lower bound exceeds upper bound", None),
    "unreachable_path_body": ("        - {body: forearm, point: [0.03, 0, -0.03]}\n",
                              "        - {body: torso, point: [0.03, 0, -0.03]}\n",
                              "body 'torso' is not on the chain from 'upper_arm' to 'forearm'", None),
    "empty_path": ("    overrides: {dW_des: 0.35}\n    path:\n      origin: {body: upper_arm, point: [-0.02, 0, -0.05]}\n"
                   "      deflections: []\n      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n",
                   "    overrides: {dW_des: 0.35}\n    path: {}\n", "empty path", "    path: {}"),
    "missing_insertion": ("      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n", "",
                          "path.insertion: missing required field", "      origin: {body: upper_arm, point: [-0.02"),
    "same_body_path": ("      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n",
                       "      insertion: {body: upper_arm, point: [-0.025, 0, 0.02]}\n",
                       "origin and insertion are both on body 'upper_arm'", None),
    "span_not_crossed": ("    spans: [elbow_flex_ext]\n    F_max: 1550", "    spans: [shoulder_flex_ext]\n    F_max: 1550",
                         "does not cross joint 'shoulder'", None),
    "yaml_syntax": ("    d2: 0.15\n", "    d2: [0.15\n", "YAML syntax error", "  - name: forearm"),
    "yaml_tab_indent": ("    d2: 0.16\n", "\td2: 0.16\n", "YAML syntax error", None),
    "wrong_format": ("format: allmin-model/1", "format: allmin-model/2", "unsupported format", None),
    "unknown_limit_law": ("limit: soft}", "limit: stiff}", "unknown limit law 'stiff'", None),
    "axis_not_unit": ("axis: [0, 1, 0], range: [-120", "axis: [0, 1, 1], range: [-120", "must be a unit vector", None),
    "universal_not_perpendicular": ("axis: [0, 1, 0], range: [-100, 10]", "axis: [-1, 0, 0], range: [-100, 10]",
                                    "must be perpendicular", None),
    "wrong_dof_count": ("  - name: elbow\n    type: revolute\n", "  - name: elbow\n    type: universal\n",
                        "a universal joint has 2 DoFs, got 1", "      - {name: elbow_flex_ext"),
    "unknown_joint_type": ("    type: revolute\n", "    type: hinge\n", "unknown value 'hinge'", None),
    "detached_body": ("  - name: elbow\n    type: revolute\n    parent: upper_arm\n    child: forearm\n    dofs:\n"
                      "      - {name: elbow_flex_ext, axis: [0, 1, 0], range: [-120, 10], limit: soft}\n", "",
                      "body 'forearm' is not connected to the root", "  - name: forearm"),
    "bad_name": ("  - name: forearm\n", "  - name: fore arm\n", "invalid name 'fore arm'", None),
    "empty_file": (BASE, "", "the file is empty", None),
    "muscle_parameter_missing": ("  R_SE: 0.01\n", "", "muscle_parameters.R_SE: missing required field", "  dW_des: 0.45"),
    "override_typo": ("overrides: {dW_des: 0.35}", "overrides: {dW_dess: 0.35}", "did you mean 'dW_des'", None),
    "negative_half_axes": ("half_axes: [0, 0]", "half_axes: [-0.01, 0]", "half-axes must not be negative", None),
    # Input text handling (issue 21): documents, tags, echoed values.
    "second_document": ("      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n",
                        "      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n---\nname: other\n",
                        "a second YAML document starts here", "---\nname: other"),
    "second_document_syntax_error": ("      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n",
                                     "      insertion: {body: forearm, point: [-0.025, 0, 0.02]}\n"
                                     "--- \nbodies: [\n", "a second YAML document starts here", "--- \n"),
    "empty_first_document": ("# A small test model", "---\n---\n# A small test model",
                             "a second YAML document starts here; an allmin file holds one document "
                             "(the first, at line 3, is empty)", "---\n# A small"),
    "null_document": (BASE, "--- ~\n", "the YAML document is empty (null)", None),
    "unknown_tag": ("    mass: 2\n", "    mass: !foo 2\n", "YAML tag '!foo' is not supported", None),
    "binary_tag": ("    mass: 1.5\n", "    mass: !!binary 1.5\n", "YAML tag '!!binary' is not supported", None),
    "str_tag": ("    mass: 2\n", "    mass: !!str 2\n", "YAML tag '!!str' is not supported", None),
    "control_characters": ("    mass: 2\n", '    mass: "\\e[31mred\\nline\\t"\n',
                           "mass: expected a number, got '\\x1b[31mred\\nline\\t'", None),
    "long_value": ("    mass: 2\n", "    mass: " + "x" * 100000 + "\n",
                   "mass: expected a number, got '" + "x" * 60 + "...' (100000 bytes)", None),
    # A plain key is at most 1024 characters in YAML (yaml-cpp: "illegal map value" beyond).
    "long_key": ("    mass: 2\n", "    mass: 2\n    " + "k" * 1000 + ": 3\n",
                 "unknown key '" + "k" * 60 + "...' (1000 bytes)", "    kkkk"),
    "unknown_dof_case": ("    spans: [elbow_flex_ext]\n    F_max: 1550", "    spans: [Elbow_Flex_Ext]\n    F_max: 1550",
                         "unknown DoF 'Elbow_Flex_Ext' (did you mean 'elbow_flex_ext'?)", None),
    # Absurd geometry: lengths and body-frame coordinates beyond 10 m, the root beyond 1 km.
    "absurd_deflection_center": ("center: [0.03, 0, -0.28]", "center: [0.03, 0, 1.2e19]",
                                 "ellipse.center[2]: 1.2e+19 m is out of range (at most 10 m", None),
    "absurd_path_point": ("      origin: {body: upper_arm, point: [0.02, 0, -0.05]}",
                          "      origin: {body: upper_arm, point: [-50, 0, -0.05]}",
                          "origin.point[0]: -50 m is out of range (at most 10 m", None),
    "absurd_body_length": ("r_x: 0.04, r_y: 0.04, h_z: 0.3", "r_x: 0.04, r_y: 0.04, h_z: 300",
                           "geometry.h_z: 300 m is out of range (at most 10 m", None),
    "absurd_segment_length": ("    d1: 0.15\n", "    d1: 15\n", "d1: 15 m is out of range", None),
    "absurd_joint_location": ("    location: [0, -0.2, 0.45]\n", "    location: [0, -0.2, 4.5e3]\n",
                              "location[2]: 4500 m is out of range (at most 10 m", None),
    "absurd_root_position": ("position: [0, 0, 1.2]", "position: [0, 0, 1.2e19]",
                             "root.position[2]: 1.2e+19 m is out of range (at most 1000 m", None),
}

for name, (old, new, expect, marker) in CASES.items():
    assert BASE.count(old) == 1 or old == BASE, f"{name}: '{old}' must occur exactly once"
    text = BASE.replace(old, new, 1) if old != BASE else new
    header = f"# expect: {expect}\n"
    if name == "empty_file":
        line = 0
        body = ""
    else:
        # The edit's own line, or the line of `marker` (the line a reader would look at, e.g.
        # the enclosing entry): its first occurrence from the edit on, else its last before.
        edit = BASE.find(old)
        index = edit
        if marker is not None:
            index = text.find(marker, edit)
            if index < 0:
                index = text.rfind(marker, 0, edit)
        assert index >= 0, f"{name}: marker not found"
        line = text.count("\n", 0, index) + 1 + 2  # two header lines
        body = text
    header += f"# line: {line}\n"
    (HERE / f"{name}.yaml").write_text(header + body)
print(f"wrote {len(CASES)} files")
