"""`allmin export mjcf|osim`: the files are written, well-formed, complete and named as the model;
in the OpenSim document every socket resolves to a declared component (as OpenSim's
ComponentPath does: absolute from the model, relative from the component owning the socket).
Bad input gives one clear error line and a non-zero exit. MuJoCo itself checks the MJCF
numerically in tests/export/mujoco_oracle_test.cpp."""
import json
import pathlib
import posixpath
import subprocess
import xml.etree.ElementTree as ET

import pytest

FRAME_TAGS = {"Ground", "Body", "PhysicalOffsetFrame"}


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=60)


@pytest.fixture(scope="module")
def info(cli):
    result = run(cli, "info", "--json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def export(cli, fmt, out, *model):
    result = run(cli, "export", fmt, *model, "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert out.is_file()
    return ET.parse(out).getroot()


def free_root_model(tmp_path, cli):
    bundled = json.loads(run(cli, "info", "--json").stdout)["file"]
    text = pathlib.Path(bundled).read_text()
    assert text.count("mode: fixed") == 1
    path = tmp_path / "allmin_free.yaml"
    path.write_text(text.replace("mode: fixed", "mode: free"))
    return path


# ---- MJCF ------------------------------------------------------------------------------------

def test_mjcf_has_every_body_dof_tendon_and_muscle_by_name(cli, info, tmp_path):
    root = export(cli, "mjcf", tmp_path / "allmin.xml")
    assert root.tag == "mujoco"
    assert root.find("compiler").get("angle") == "radian"
    assert root.find("compiler").get("inertiafromgeom") == "false"
    bodies = root.find("worldbody").iter("body")
    assert sorted(b.get("name") for b in bodies) == sorted(b["name"] for b in info["bodies"])
    hinges = [j.get("name") for j in root.iter("joint")]
    assert hinges == [d["name"] for d in info["dofs"]]  # the file's depth-first order is ours
    assert [t.get("name") for t in root.find("tendon")] == [m["name"] for m in info["muscles"]]
    assert [a.get("name") for a in root.find("actuator")] == [m["name"] for m in info["muscles"]]
    sites = {s.get("name") for s in root.find("worldbody").iter("site")}
    assert len(sites) == sum(m["path_points"] for m in info["muscles"])
    for tendon in root.find("tendon"):
        names = [s.get("site") for s in tendon]
        assert names[0] == tendon.get("name") + "_origin"
        assert names[-1] == tendon.get("name") + "_insertion"
        assert set(names) <= sites
    for body in root.find("worldbody").iter("body"):
        inertial = body.find("inertial")
        assert inertial is not None and float(inertial.get("mass")) > 0
        for geom in body.findall("geom"):
            assert geom.get("contype") == "0" and geom.get("conaffinity") == "0"


def test_mjcf_of_a_free_root_has_a_free_joint(cli, tmp_path):
    root = export(cli, "mjcf", tmp_path / "free.xml", str(free_root_model(tmp_path, cli)))
    pelvis = root.find("worldbody/body")
    assert pelvis.get("name") == "pelvis"
    assert pelvis.find("freejoint").get("name") == "pelvis_root"


# ---- OpenSim ---------------------------------------------------------------------------------

def components(model):
    """Every named object under the Model, by its OpenSim path (unnamed property elements such
    as <objects> or <coordinates> are transparent), and every socket with its owner's path."""
    paths, sockets = {}, []

    def walk(element, path):
        for child in element:
            if child.tag.startswith("socket_"):
                sockets.append((path, child.tag, (child.text or "").strip()))
                continue
            name = child.get("name")
            child_path = f"{path}/{name}" if name is not None else path
            if name is not None:
                assert child_path not in paths, f"duplicate component path {child_path}"
                paths[child_path] = child
            walk(child, child_path)

    walk(model, "")
    return paths, sockets


def resolve(owner, target):
    joined = target if target.startswith("/") else posixpath.join(owner, target)
    return posixpath.normpath(joined)


def check_osim(root, info_dofs, muscles):
    assert root.tag == "OpenSimDocument" and root.get("Version") == "40000"
    model = root.find("Model")
    paths, sockets = components(model)
    assert len(sockets) > 0
    for owner, tag, target in sockets:
        resolved = resolve(owner, target)
        assert resolved in paths, f"{owner}: {tag} '{target}' does not resolve"
        assert paths[resolved].tag in FRAME_TAGS, f"{owner}: {tag} '{target}' is not a frame"

    joints = model.find("JointSet/objects")
    coordinates = [c.get("name") for j in joints for c in j.findall("coordinates/Coordinate")]
    assert coordinates == info_dofs
    for joint in joints.findall("CustomJoint"):
        own = {c.get("name") for c in joint.findall("coordinates/Coordinate")}
        used = [a.findtext("coordinates").strip()
                for a in joint.findall("SpatialTransform/TransformAxis")]
        assert {u for u in used if u} == own, joint.get("name")

    forces = model.find("ForceSet/objects")
    found = forces.findall("Thelen2003Muscle")
    assert [m.get("name") for m in found] == [m["name"] for m in muscles]
    for muscle, expected in zip(found, muscles):
        points = muscle.findall("GeometryPath/PathPointSet/objects/PathPoint")
        assert len(points) == expected["path_points"]
        assert float(muscle.findtext("max_isometric_force")) == expected["F_max"]
        assert float(muscle.findtext("optimal_fiber_length")) == expected["l_CEopt"]
        assert float(muscle.findtext("tendon_slack_length")) == expected["l_SEE0"]
    for force in forces:
        if force.find("coordinate") is not None:
            assert force.findtext("coordinate") in coordinates, force.get("name")
    return model, coordinates


def test_osim_is_complete_and_every_socket_resolves(cli, info, tmp_path):
    root = export(cli, "osim", tmp_path / "allmin.osim")
    model, coordinates = check_osim(root, [d["name"] for d in info["dofs"]], info["muscles"])
    assert len(coordinates) == 20
    assert len(model.findall("ForceSet/objects/Thelen2003Muscle")) == 36
    bodies = [b.get("name") for b in model.findall("BodySet/objects/Body")]
    assert bodies == [b["name"] for b in info["bodies"]]
    # Ranges are the model's, in rad.
    by_name = {c.get("name"): c for c in model.iter("Coordinate")}
    for d in info["dofs"]:
        lo, hi = (float(x) for x in by_name[d["name"]].findtext("range").split())
        assert lo == pytest.approx(d["range_deg"][0] * 3.141592653589793 / 180, abs=1e-12)
        assert hi == pytest.approx(d["range_deg"][1] * 3.141592653589793 / 180, abs=1e-12)
    universal = model.find("JointSet/objects/CustomJoint[@name='lumbar_spine']")
    axes = universal.findall("SpatialTransform/TransformAxis")
    assert [a.findtext("coordinates").strip() for a in axes[:3]] == [
        "lumbar_bend", "lumbar_flex_ext", ""]


def test_osim_of_a_free_root(cli, tmp_path):
    path = free_root_model(tmp_path, cli)
    info = json.loads(run(cli, "info", "--json", str(path)).stdout)
    dofs = [d["name"] for d in info["dofs"]]
    root = export(cli, "osim", tmp_path / "free.osim", str(path))
    # FreeJoint lists rotations before translations; the model lists [tx, ty, tz, rx, ry, rz].
    expected = dofs[3:6] + dofs[0:3] + dofs[6:]
    model, _ = check_osim(root, expected, info["muscles"])
    free = model.find("JointSet/objects/FreeJoint")
    assert free.get("name") == "pelvis_root"


# ---- errors ----------------------------------------------------------------------------------

def test_standard_output(cli):
    result = run(cli, "export", "mjcf", "-o", "-")
    assert result.returncode == 0, result.stderr
    assert ET.fromstring(result.stdout).tag == "mujoco"


def test_missing_model_file(cli, tmp_path):
    missing = tmp_path / "nope.yaml"
    result = run(cli, "export", "mjcf", str(missing), "-o", str(tmp_path / "x.xml"))
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(str(missing)), result.stderr
    assert not (tmp_path / "x.xml").exists()


def test_unknown_format(cli, tmp_path):
    result = run(cli, "export", "mjfc", "-o", str(tmp_path / "x.xml"))
    assert result.returncode == 1
    assert result.stderr.strip() == (
        "allmin: error: export: unknown format 'mjfc' (did you mean 'mjcf'?)")


def test_unwritable_output(cli, tmp_path):
    out = tmp_path / "no-such-folder" / "allmin.osim"
    result = run(cli, "export", "osim", "-o", str(out))
    assert result.returncode == 1
    line = result.stderr.strip()
    assert line.startswith(f"allmin: error: export: cannot write '{out}' (-o)"), line
    assert "No such file or directory" in line


def test_output_required_and_timestep_positive(cli, tmp_path):
    assert run(cli, "export", "mjcf").returncode != 0
    result = run(cli, "export", "mjcf", "-o", str(tmp_path / "x.xml"), "--timestep", "0")
    assert result.returncode == 1
    assert "--timestep" in result.stderr
