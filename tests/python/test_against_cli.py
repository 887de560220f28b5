# The Python results equal the C++ ones: the JSON of `build/swivel ... --json`
# on random poses, bit for bit (the same library calls, the same inputs: the
# poses go to the CLI as --position/--rpy with round-trip decimal numbers).
import numpy as np
import pytest

from conftest import cli_json, csv3, num, random_q, swivel


def random_pose(robot, rng):
    """A reachable random pose: the flange of a random q, given as position + rpy."""
    for _ in range(100):
        p = rng.uniform([-0.6, -0.6, 0.0], [0.6, 0.6, 1.1])
        rpy = rng.uniform(-np.pi, np.pi, 3)
        rpy[1] /= 2
        T = swivel.pose(p, rpy=rpy)
        if swivel.ik(robot, T, 0.0, 0) is not None:
            return p, rpy, T
    raise AssertionError("no reachable pose drawn")


@pytest.mark.parametrize("k", range(6))
def test_fk_matches_cli(robot, rng, k):
    q = random_q(robot, rng, 1)[0]
    j = cli_json("fk", "--q", csv3(q))
    T = swivel.fk(robot, q)
    np.testing.assert_array_equal(T[:3, 3], j["flange"]["position"])
    np.testing.assert_array_equal(T[:3, :3], j["flange"]["rotation"])
    assert swivel.psi_of(robot, q) == j["psi"]
    assert swivel.gc_of(q) == j["gc"]
    frames = swivel.fk(robot, q, frames=True)
    np.testing.assert_array_equal(frames["elbow"], j["elbow"])
    np.testing.assert_array_equal(frames["wrist"], j["wrist"])
    j1 = cli_json("fk", "--q", csv3(q), "--psi-ref", "seed001")
    assert swivel.psi_of(robot, q, psi_ref="seed001") == j1["psi"]


@pytest.mark.parametrize("k", range(6))
def test_ik_and_arcs_match_cli(robot, rng, k):
    p, rpy, T = random_pose(robot, rng)
    psi = rng.uniform(-np.pi, np.pi)
    for ref in ("shimizu", "seed001"):
        j = cli_json("ik", "--position", csv3(p), "--rpy", csv3(rpy), "--psi", num(psi), "--gc", "all", "--psi-ref", ref)
        Q = swivel.ik_all(robot, T, psi, psi_ref=ref)
        for s in j["solutions"]:
            np.testing.assert_array_equal(Q[s["gc"]], s["q"])
            np.testing.assert_array_equal(swivel.ik(robot, T, psi, s["gc"], psi_ref=ref), s["q"])
            assert (swivel.ik(robot, T, psi, s["gc"], psi_ref=ref, limits=True) is not None) == s["within_limits"]
        a = cli_json("arcs", "--position", csv3(p), "--rpy", csv3(rpy), "--psi-ref", ref)
        arcs = swivel.arcs_all(robot, T, psi_ref=ref)
        for g in a["arcs"]:
            np.testing.assert_array_equal(arcs[g["gc"]].reshape(-1, 2), np.array(g["intervals"]).reshape(-1, 2))
            np.testing.assert_array_equal(swivel.arcs(robot, T, g["gc"], psi_ref=ref), arcs[g["gc"]])
    w = cli_json("arcs", "--position", csv3(p), "--rpy", csv3(rpy), "--joints", "wrist")
    for g in w["arcs"]:
        np.testing.assert_array_equal(swivel.arcs(robot, T, g["gc"], joints="wrist").reshape(-1, 2),
                                      np.array(g["intervals"]).reshape(-1, 2))


@pytest.mark.parametrize("k", range(4))
def test_stiffness_and_manipulability_match_cli(robot, rng, k):
    q = random_q(robot, rng, 1)[0]
    u = rng.normal(size=3)
    j = cli_json("stiffness", "--q", csv3(q), "--direction", csv3(u))
    s = swivel.stiffness(robot, q, direction=u, full=True)
    assert s["singular"] == j["singular"]
    np.testing.assert_array_equal(s["C"], j["C"])
    if not j["singular"]:
        np.testing.assert_array_equal(s["K"], j["K"])
        np.testing.assert_array_equal(swivel.stiffness(robot, q), j["K"])
        assert s["k_xx"] == j["k_xx"]
    assert s["k_dir"] == j["k_dir"]
    np.testing.assert_array_equal(s["compliance_axes"], j["compliance_ellipsoid"]["axes"])
    toward = swivel.fk(robot, q, frames=True)["wrist"] + rng.normal(size=3) * 0.1
    m = cli_json("manip", "--q", csv3(q), "--toward", csv3(toward))
    mp, M = swivel.manipulability(robot, q, toward=toward)
    for name in ("whole", "position", "orientation"):
        e, je = getattr(mp, name), m["ellipsoids"][name]
        np.testing.assert_array_equal(e.sigma, je["axes"])
        np.testing.assert_array_equal(e.axes.T, je["directions"])
        assert e.yoshikawa == je["yoshikawa"] and e.inverse_condition == je["condition_number"]
    assert M == m["M"]


def test_sweep_matches_cli(robot, rng):
    p, rpy, T = random_pose(robot, rng)
    j = cli_json("sweep", "--position", csv3(p), "--rpy", csv3(rpy), "--samples", "48")
    s = swivel.sweep(robot, T, samples=48)
    np.testing.assert_array_equal(s["psi"], j["psi"])
    for g in j["gc"]:
        gc = g["gc"]
        np.testing.assert_array_equal(s["q"][gc], g["q"])
        np.testing.assert_array_equal(s["within_limits"][gc], g["within_limits"])
        np.testing.assert_array_equal(s["branch_break"][gc], g["branch_break"])
        for name in ("k_xx", "k_u", "yoshikawa", "c_G", "c_M", "c_TOT"):
            np.testing.assert_array_equal(s[name][gc], g[name], err_msg=name)


WALL = ("floor_z_m: 0\nobstacles:\n"
        "  - {name: wall, box: {size_m: [0.04, 1.2, 1.0]}, position_m: [0.62, 0, 0.55], rpy_deg: [0, 0, 10]}\n")


def test_free_arcs_and_sweep_in_a_cell_match_cli(robot, tmp_path):
    """free_arcs and sweep(environment=) are `swivel arcs/sweep --environment` (issue 15), near a wall."""
    env = tmp_path / "wall.yaml"
    env.write_text(WALL)
    p, rpy = np.array([0.45, 0.1, 0.5]), np.array([3.1, 0.2, 0.0])
    T = swivel.pose(p, rpy=rpy)
    a = cli_json("arcs", "--position", csv3(p), "--rpy", csv3(rpy), "--environment", env)
    fa = swivel.free_arcs(robot, T, str(env))
    assert len(fa) == 8
    blocked = 0
    for g in a["arcs"]:
        mine = fa[g["gc"]]
        np.testing.assert_array_equal(mine["limits"].reshape(-1, 2), np.array(g["intervals"]).reshape(-1, 2))
        np.testing.assert_array_equal(mine["free"].reshape(-1, 2), np.array(g["free"]).reshape(-1, 2))
        assert [(c["from"], c["to"], list(c["pair"]), c["grazing"]) for c in mine["collisions"]] == \
               [(c["from"], c["to"], c["pair"], c["grazing"]) for c in g["collisions"]]
        blocked += len(mine["collisions"])
    assert blocked >= 4  # the wall blocks arcs of at least 4 configurations
    s = cli_json("sweep", "--position", csv3(p), "--rpy", csv3(rpy), "--samples", "24", "--environment", env)
    sw = swivel.sweep(robot, T, samples=24, environment=str(env))
    for g in s["gc"]:
        np.testing.assert_array_equal(sw["clearance_m"][g["gc"]], g["clearance_m"])
        np.testing.assert_array_equal(sw["collides"][g["gc"]], g["collides"])
    assert sw["collides"].any() and not sw["collides"].all()
    assert "clearance_m" not in swivel.sweep(robot, T, samples=24)
    with pytest.raises(ValueError, match="urdf: only with environment"):
        swivel.sweep(robot, T, urdf="x.urdf")
    bad = tmp_path / "bad.yaml"
    bad.write_text("obstacles:\n  - {name: a, sphere: {radius: 0.1}}\n")
    with pytest.raises(ValueError, match=r"bad.yaml:2: obstacles\[0\].sphere.radius: unknown key"):
        swivel.free_arcs(robot, T, str(bad))
