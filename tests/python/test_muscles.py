"""Muscles from Python: path lengths and moment arms against the independent numpy
implementation in tools/check_paths.py, the sign convention, generalized forces, the static
equilibrium, the MTU and activation bindings, and argument checking."""
import importlib.util
import pathlib

import numpy as np
import pytest

import allmin

REPO = pathlib.Path(__file__).resolve().parents[2]


def load_check_paths():
    """tools/check_paths.py as a module: forward kinematics and path lengths in plain numpy,
    written from docs/model-format.md without the C++ code."""
    spec = importlib.util.spec_from_file_location("check_paths", REPO / "tools" / "check_paths.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


@pytest.fixture(scope="module")
def checker():
    return load_check_paths()


@pytest.fixture(scope="module")
def reference(model, checker):
    return checker.Model(checker.load(model.source_file))


def random_postures(model, n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = model.dof_range_lower, model.dof_range_upper
    return [lo + rng.random(model.nv) * (hi - lo) for _ in range(n)]


def test_names_and_shapes(model, reference):
    n, nv = model.nmuscle, model.nv
    assert (n, nv) == (36, 20)
    # The reference implementation indexes DoFs and muscles in model-file order, as we do.
    assert [d["name"] for d in reference.dofs] == model.dof_names
    assert [m["name"] for m in reference.muscles] == model.muscle_names
    q = model.neutral_q()
    assert model.muscle_lengths(q).shape == (n,)
    assert model.moment_arms(q).shape == (n, nv)
    assert model.muscle_velocities(q, np.zeros(nv)).shape == (n,)
    assert model.muscle_generalized_forces(q, np.ones(n)).shape == (nv,)
    assert model.equilibrium_lce(q, 0.5).shape == (n,)
    assert model.activation_rhs(np.zeros(n), np.zeros(n)).shape == (n,)
    assert model.activity(np.zeros(n), model.muscle_rest_lengths).shape == (n,)
    points = model.path_points(q)
    assert len(points) == n
    # Every bundled path: origin, two fixed via points, insertion.
    assert all(p.shape == (4, 3) for p in points)

    rest = model.muscle_rest_lengths
    for i, name in enumerate(model.muscle_names):
        p = model.muscle_parameters(name)
        assert rest[i] == p["l_CEopt"] + p["l_SEE0"]
        spans = model.muscle_spans(name)
        assert set(spans) <= set(model.muscle_dof[i])
        # Every DoF of the crossed joint, e.g. both DoFs of a universal joint.
        joints = {model.dof_joint[model.dof_names.index(d)] for d in spans}
        expected = [d for d, j in zip(model.dof_names, model.dof_joint) if j in joints]
        assert model.muscle_dof[i] == expected
    ef = model.muscle_names.index("EF_r")
    assert model.muscle_dof[ef] == ["elbow_r_flex_ext"]
    hip = model.muscle_names.index("HF_r")
    assert model.muscle_dof[hip] == ["hip_r_flex_ext", "hip_r_abd_add"]
    assert model.dof_joint[model.dof_names.index("knee_r_flex_ext")] == "knee_r"


def test_dof_joints_of_a_free_root(tmp_path):
    text = pathlib.Path(allmin.bundled_model_path()).read_text()
    assert text.count("  mode: fixed") == 1
    path = tmp_path / "free.yaml"
    path.write_text(text.replace("  mode: fixed", "  mode: free"))
    free = allmin.Model.load(str(path))
    fixed = allmin.Model.load()
    assert free.nv == fixed.nv + 6 and free.nq == fixed.nq + 7
    # The six root DoFs belong to no joint (dof_joint is -1 there): None, not joint_names[-1].
    assert free.dof_joint[:6] == [None] * 6
    assert free.dof_joint[6:] == fixed.dof_joint
    # The root's pose moves the body rigidly: same lengths, no moment arm about the root DoFs.
    q = free.neutral_q()
    q[7:] = random_postures(fixed, 1, 5)[0]
    np.testing.assert_allclose(free.muscle_lengths(q), fixed.muscle_lengths(q[7:]), rtol=0,
                               atol=1e-14)
    R = free.moment_arms(q)
    assert np.all(R[:, :6] == 0)
    np.testing.assert_allclose(R[:, 6:], fixed.moment_arms(q[7:]), rtol=0, atol=1e-14)


def test_lengths_and_path_points_match_independent_kinematics(model, reference):
    """20 random postures within the ranges: L and the world path points agree with
    check_paths.py's forward kinematics to 1e-12 m."""
    worst_length = worst_point = 0.0
    for q in random_postures(model, 20, seed=2024):
        lengths = model.muscle_lengths(q)
        points = model.path_points(q)
        pose = reference.fk(q)
        for i, m in enumerate(reference.muscles):
            assert abs(lengths[i] - reference.length(m, q)) <= 1e-12, m["name"]
            want = np.array([pose[b][0] + pose[b][1] @ p for b, p in reference.path_points(m)])
            np.testing.assert_allclose(points[i], want, rtol=0, atol=1e-12, err_msg=m["name"])
            worst_length = max(worst_length, abs(lengths[i] - reference.length(m, q)))
            worst_point = max(worst_point, np.max(np.abs(points[i] - want)))
    assert worst_length <= 1e-12 and worst_point <= 1e-12


def test_moment_arms_match_finite_differences(model, reference):
    """dL/dq equals central differences of our own muscle_lengths in every DoF, and of the
    independent lengths in the spanned DoF; it is exactly zero off muscle_dof."""
    h = 1e-6
    for q in random_postures(model, 5, seed=7):
        R = model.moment_arms(q)
        fd = np.empty_like(R)
        for k in range(model.nv):
            dq = np.zeros(model.nv)
            dq[k] = h
            fd[:, k] = (model.muscle_lengths(q + dq) - model.muscle_lengths(q - dq)) / (2 * h)
        np.testing.assert_allclose(R, fd, rtol=0, atol=1e-7)
        for i, m in enumerate(reference.muscles):
            d = model.dof_names.index(model.muscle_spans(m["name"])[0])
            assert abs(R[i, d] - reference.moment_arm(m, q, d)) <= 1e-7, m["name"]
            off = [k for k, name in enumerate(model.dof_names)
                   if name not in model.muscle_dof[i]]
            assert np.all(R[i, off] == 0)


def test_moment_arm_signs_follow_the_muscle_names(model, checker):
    """dL/dq > 0 means the muscle lengthens as q grows, so its tension drives q negative: at
    neutral each muscle's dL/dq has the sign opposite to its named direction of motion."""
    R = model.moment_arms(model.neutral_q())
    for i, name in enumerate(model.muscle_names):
        dof_pattern, motion = checker.MUSCLE_TYPES[model.muscle_type[i]]
        side = name[-1] if name[-2:] in ("_r", "_l") else None
        d = model.dof_names.index(dof_pattern.format(s=side))
        assert np.sign(R[i, d]) == -motion, name
    # A spot value from the geometry alone: EF_r's two via points lie at the same distance in
    # front of the elbow axis (the calibration scales them toward the joint centre alike), so
    # in the neutral posture its crossing segment is parallel to the arm and dL/dq equals that
    # distance.
    names = model.muscle_names
    elbow = model.dof_names.index("elbow_r_flex_ext")
    ef = next(m for m in checker.load(model.source_file)["muscles"] if m["name"] == "EF_r")
    via = [d["ellipse"]["center"] for d in ef["path"]["deflections"]]
    assert via[0][0] == via[1][0] and via[0][1] == via[1][1] == 0
    assert R[names.index("EF_r"), elbow] == pytest.approx(via[0][0], abs=1e-12)


def test_velocities_and_generalized_forces(model):
    rng = np.random.default_rng(3)
    for q in random_postures(model, 5, seed=11):
        R = model.moment_arms(q)
        qd = rng.uniform(-2, 2, model.nv)
        v = model.muscle_velocities(q, qd)
        np.testing.assert_allclose(v, R @ qd, rtol=0, atol=1e-14)
        h = 1e-6
        fd = (model.muscle_lengths(q + h * qd) - model.muscle_lengths(q - h * qd)) / (2 * h)
        np.testing.assert_allclose(v, fd, rtol=0, atol=1e-7)
        F = rng.uniform(0, 5000, model.nmuscle)
        tau = model.muscle_generalized_forces(q, F)
        np.testing.assert_allclose(tau, -R.T @ F, rtol=1e-13, atol=1e-10)
    # A single elbow flexor under tension drives the elbow into flexion (q < 0).
    F = np.zeros(model.nmuscle)
    F[model.muscle_names.index("EF_r")] = 1000
    tau = model.muscle_generalized_forces(model.neutral_q(), F)
    elbow = model.dof_names.index("elbow_r_flex_ext")
    assert tau[elbow] < 0 and np.count_nonzero(tau) == 1


@pytest.mark.parametrize("a", [0.01, 0.5, 1.0, "per-muscle"])
def test_equilibrium_has_no_ce_velocity(model, a):
    q = random_postures(model, 1, seed=13)[0]
    if a == "per-muscle":
        a = np.linspace(0.05, 1, model.nmuscle)
    a_each = np.broadcast_to(a, (model.nmuscle,))
    l_ce, status = model.equilibrium_lce(q, a, return_status=True)
    np.testing.assert_array_equal(model.equilibrium_lce(q, a), l_ce)
    assert status == ["ok"] * model.nmuscle
    L = model.muscle_lengths(q)
    l_see0 = np.array([model.muscle_parameters(n)["l_SEE0"] for n in model.muscle_names])
    # Between the shortest length searched and the length at which the tendon goes slack
    # (reached with a = 0 where the PEE is slack too: no force at all).
    assert np.all(l_ce > 0) and np.all(l_ce <= L - l_see0)
    assert np.all(l_ce[a_each > 0] < L[a_each > 0] - l_see0[a_each > 0])
    for i, name in enumerate(model.muscle_names):
        out = allmin.mtu_eval(model, name, l_ce[i], L[i], 0.0, a_each[i])
        F_max = model.muscle_parameters(name)["F_max"]
        # At rest in equilibrium the CE does not move and the forces balance.
        assert abs(out["dl_CE"][0]) <= 1e-9, name
        assert out["F_SEE"][0] == pytest.approx(out["F_CE"][0] + out["F_PEE"][0],
                                                abs=1e-9 * F_max), name
        assert out["F_SEE"][0] > 0 or a_each[i] == 0, name


def test_equilibrium_statuses(model):
    l_ce, status = model.equilibrium_lce(model.neutral_q(), np.zeros(model.nmuscle),
                                         return_status=True)
    assert status == ["ok"] * model.nmuscle
    assert all(isinstance(s, str) for s in status)


def test_equilibrium_without_activity(model):
    """A passive muscle whose PEE is slack rests with its tendon just taut: l_CE = L - l_SEE0."""
    l_see0 = np.array([model.muscle_parameters(n)["l_SEE0"] for n in model.muscle_names])
    for q in random_postures(model, 20, seed=1):
        l_ce, status = model.equilibrium_lce(q, 0.0, return_status=True)
        assert status == ["ok"] * model.nmuscle
        L = model.muscle_lengths(q)
        slack_pee = [i for i, name in enumerate(model.muscle_names)
                     if allmin.mtu_eval(model, name, L[i] - l_see0[i], L[i], 0, 0)["F_PEE"][0] == 0]
        np.testing.assert_allclose(l_ce[slack_pee], (L - l_see0)[slack_pee], rtol=0, atol=1e-12)


def test_mtu_eval(model):
    p = model.muscle_parameters("KE_r")
    l_opt, l_see0, F_max = p["l_CEopt"], p["l_SEE0"], p["F_max"]
    # Fully active CE at l_CEopt, MTU at rest, tendon stretched by 2 %, 5 % and 10 %: the
    # tendon force is below, below and above F_max.
    l_mtu = l_opt + np.array([1.02, 1.05, 1.10]) * l_see0
    out = allmin.mtu_eval(model, "KE_r", l_opt, l_mtu, 0.0, 1.0)
    assert set(out) == {"F_MTU", "dl_CE", "F_SEE", "F_PEE", "F_isom", "F_CE", "F_SDE", "branch"}
    for key in out:
        assert len(out[key]) == 3, key
    np.testing.assert_array_equal(out["F_isom"], 1.0)  # at l_CEopt
    np.testing.assert_allclose(out["F_MTU"], out["F_SEE"] + out["F_SDE"], rtol=1e-14)
    # The force balance that dl_CE solves: F_CE + F_PEE = F_SEE + F_SDE.
    np.testing.assert_allclose(out["F_CE"] + out["F_PEE"], out["F_MTU"], rtol=0,
                               atol=1e-9 * F_max)
    # A tendon weaker than the CE lets it shorten (concentric), a stronger one stretches it.
    assert out["branch"] == ["concentric", "concentric", "eccentric"]
    assert out["dl_CE"][0] < out["dl_CE"][1] < 0 < out["dl_CE"][2]
    assert out["F_SEE"][1] < F_max < out["F_SEE"][2]
    # Lengthening the MTU faster raises the force (the CE and the damper resist).
    dl_mtu = np.array([-0.5, 0.0, 0.5])
    fast = allmin.mtu_eval(model, "KE_r", l_opt, l_mtu[1], dl_mtu, 1.0)
    assert np.all(np.diff(fast["F_MTU"]) > 0) and np.all(np.diff(fast["dl_CE"]) > 0)
    assert fast["F_MTU"][1] == out["F_MTU"][1]
    # Scalars broadcast; all-scalar calls give length-1 arrays.
    one = allmin.mtu_eval(model, "KE_r", l_opt, l_mtu[2], 0.0, 1.0)
    assert one["F_MTU"].shape == (1,) and one["branch"] == ["eccentric"]
    assert one["F_MTU"][0] == out["F_MTU"][2]
    # Elementwise over several 1-D arrays equals one call per element.
    l_ce = np.linspace(0.8, 1.2, 5) * l_opt
    a = np.linspace(0, 1, 5)
    many = allmin.mtu_eval(model, "KE_r", l_ce, np.full(5, l_mtu[1]), np.zeros(5), a)
    for i in range(5):
        single = allmin.mtu_eval(model, "KE_r", l_ce[i], l_mtu[1], 0.0, a[i])
        for key in ("F_MTU", "dl_CE", "F_CE", "F_PEE", "F_SEE", "F_SDE", "F_isom"):
            assert many[key][i] == single[key][0], key
    # The SEE is slack below l_SEE0.
    slack = allmin.mtu_eval(model, "KE_r", l_opt, l_opt + 0.9 * l_see0, 0.0, 0.0)
    assert slack["F_SEE"][0] == 0


def test_activation_rhs_and_activity_closed_form(model):
    p = model.activation
    assert p["rho_model"] == "rockenfeller_guenther_2018"
    n = model.nmuscle
    rng = np.random.default_rng(5)
    u = rng.uniform(-0.5, 1.5, n)  # outside [0, 1] too: clamped
    gamma = rng.uniform(0, 1, n)
    np.testing.assert_allclose(model.activation_rhs(u, gamma),
                               p["M_H"] * (np.clip(u, 0, 1) - gamma), rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(model.activation_rhs(1.0, gamma), p["M_H"] * (1 - gamma),
                               rtol=1e-15)
    np.testing.assert_array_equal(model.activation_rhs(0.3, 0.3), np.zeros(n))

    l_opt = np.array([model.muscle_parameters(m)["l_CEopt"] for m in model.muscle_names])
    l_ce = l_opt * rng.uniform(0.5, 1.5, n)
    w = (gamma * p["gamma_c"] * p["rho0"] * l_ce / l_opt) ** p["nu"]
    a = model.activity(gamma, l_ce)
    np.testing.assert_allclose(a, (p["a0"] + w) / (1 + w), rtol=1e-14)
    np.testing.assert_array_equal(model.activity(0.0, l_ce), np.full(n, p["a0"]))
    assert np.all(np.diff(model.activity(np.linspace(0, 1, n), l_opt)) > 0)


def test_errors(model):
    n, nv = model.nmuscle, model.nv
    q = model.neutral_q()
    bad_q = q.copy()
    bad_q[3] = np.nan
    for call in (model.muscle_lengths, model.moment_arms, model.path_points):
        with pytest.raises(ValueError, match="q must be a 1-D array of 20"):
            call(q[:-1])
        with pytest.raises(ValueError, match=r"q\[3\] is not finite"):
            call(bad_q)
    with pytest.raises(ValueError, match="qd"):
        model.muscle_velocities(q, np.zeros(nv + 1))
    with pytest.raises(ValueError, match="f_mtu"):
        model.muscle_generalized_forces(q, np.zeros(n - 1))
    with pytest.raises(ValueError, match=r"f_mtu\[0\] is not finite"):
        model.muscle_generalized_forces(q, np.r_[np.inf, np.zeros(n - 1)])
    with pytest.raises(ValueError, match="a must be a scalar or a 1-D array of 36"):
        model.equilibrium_lce(q, np.zeros(3))
    with pytest.raises(ValueError, match="outside"):
        model.equilibrium_lce(q, 1.5)
    with pytest.raises(ValueError, match="a is not finite"):
        model.equilibrium_lce(q, np.nan)
    with pytest.raises(ValueError, match="gamma"):
        model.activation_rhs(np.zeros(n), np.zeros((n, 1)))
    with pytest.raises(ValueError, match=r"u\[2\] is not finite"):
        model.activation_rhs(np.r_[0, 0, np.nan, np.zeros(n - 3)], 0.0)
    with pytest.raises(ValueError, match="l_ce"):
        model.activity(0.5, np.zeros(n + 1))

    with pytest.raises(KeyError, match="no muscle named 'EF_x'"):
        allmin.mtu_eval(model, "EF_x", 0.1, 0.3, 0, 0.5)
    with pytest.raises(ValueError, match=r"l_ce\[1\] is not finite"):
        allmin.mtu_eval(model, "EF_r", [0.1, np.nan], 0.3, 0, 0.5)
    with pytest.raises(ValueError, match="dl_mtu is not finite"):
        allmin.mtu_eval(model, "EF_r", 0.1, 0.3, np.inf, 0.5)
    with pytest.raises(ValueError, match="same length"):
        allmin.mtu_eval(model, "EF_r", np.ones(3), np.ones(4), 0, 0.5)
    with pytest.raises(ValueError, match=r"l_mtu must be a scalar or a 1-D array, got shape \(2, 2\)"):
        allmin.mtu_eval(model, "EF_r", 0.1, np.ones((2, 2)), 0, 0.5)
    with pytest.raises(ValueError, match=r"a\[1\] = -0.1.* is outside \[0, 1\]"):
        allmin.mtu_eval(model, "EF_r", 0.1, 0.3, 0, [0.5, -0.1])
    with pytest.raises(KeyError, match="no muscle named 'nope'"):
        model.muscle_parameters("nope")
