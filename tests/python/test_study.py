# Studies from Python: the same numbers as `swivel study` (its CSV files
# print 10 significant digits, summary.json full precision), placement_cells
# equal to the study's placement bit for bit, pickling, pandas tables.
import csv
import json
import pickle

import numpy as np
import pytest

from conftest import REPO, run_cli, swivel


def small_study_text():
    """seed000 on coarse grids (the test stays short on 2 cores)."""
    text = (REPO / "assets/studies/seed000_thin_wall.yaml").read_text()
    text = text.replace("points: 36", "points: 12")
    text = text.replace("x_m: [0.0, 0.85, 101]", "x_m: [0.0, 0.85, 9]").replace("z_m: [-0.45, 1.15, 101]", "z_m: [-0.45, 1.15, 9]")
    text = text.replace("x_m: [0.0, 0.85, 51]", "x_m: [0.2, 0.8, 5]").replace("z_m: [-0.45, 1.15, 51]", "z_m: [0.0, 0.7, 6]")
    text = text.replace("resolution_deg: 0.5", "resolution_deg: 2.0")
    return text


@pytest.fixture(scope="module")
def study_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("study") / "small.yaml"
    p.write_text(small_study_text())
    return p


@pytest.fixture(scope="module")
def study(study_file):
    return swivel.load_study(str(study_file))


@pytest.fixture(scope="module")
def results(study):
    return swivel.run_study(study, threads=2)


@pytest.fixture(scope="module")
def cli_out(study_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli")
    run_cli("study", str(study_file), "-o", str(out))
    return out


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def test_plan_equals_cli(study, results, cli_out):
    # seed000's profile placement has no plan (a point outside the limits: summary.json says why);
    # the plan at the best placement is compared number by number.
    summary = json.loads((cli_out / "summary.json").read_text())
    assert results.plan["found"] == summary["profile"]["plan"]["found"]
    if not results.plan["found"]:
        assert results.plan["why"] == summary["profile"]["plan"]["why"]
    rows = read_csv(cli_out / "best_plan.csv")
    plan = results.best_profile["plan"]
    assert plan["found"] and len(rows) == len(plan["gc"]) == len(study.s)
    for k, r in enumerate(rows):
        assert int(r["gc"]) == plan["gc"][k]
        assert close(float(r["psi_deg"]), np.degrees(plan["psi"][k]))
        for i in range(7):
            assert close(float(r[f"q{i + 1}_deg"]), np.degrees(plan["q"][k, i]))
        assert close(float(r["k_xx"]), plan["metric"][k])
        assert close(float(r["speed_ratio"]), plan["speed_ratio"][k])
        assert int(r["limiting_joint"] or 0) == plan["limiting_joint"][k]
        assert int(r["speed_binds"]) == plan["speed_binds"][k]
        # The study has a cell: each step's clearance to it and the closest pair, as plan.csv.
        assert close(float(r["clearance_m"]), plan["clearance_m"][k]) and r["closest_pair"] == plan["closest_pair"][k]


def test_maps_and_placement_equal_cli(results, cli_out):
    rows = read_csv(cli_out / "maps.csv")
    m = results.maps
    assert len(rows) == m["some_psi"].size
    assert [int(r["some_psi"]) for r in rows] == m["some_psi"].ravel().tolist()
    assert [int(r["constant_psi"]) for r in rows] == m["constant_psi"].ravel().tolist()
    rows = read_csv(cli_out / "placement.csv")
    p = results.placement
    assert [int(r["planned"]) for r in rows] == p["planned"].ravel().astype(int).tolist()
    for r, s in zip(rows, p["score"].ravel()):
        if r["planned"] == "1":
            assert close(float(r["score"]), s)
    summary = json.loads((cli_out / "summary.json").read_text())
    best = summary["placement"]["best"]
    b = p["best"]
    assert p["score"].ravel()[b] == best["score"] and p["mean"].ravel()[b] == best["mean"]
    assert p["x"][b % len(p["x"])] == best["x_m"] and p["z"][b // len(p["x"])] == best["z_m"]
    assert results.best_profile["plan"]["mean"] == summary["best_placement_profile"]["plan"]["mean"]


def test_placement_cells_equal_the_studys_placement(study, results):
    p = results.placement
    cells = study.placement_grid_cells()
    assert cells.shape == (p["planned"].size, 4)
    got = swivel.placement_cells(study, cells, threads=1)
    for k in ("planned", "score", "mean", "std", "worst", "gc"):
        assert got[k].tobytes() == p[k].ravel().tobytes(), k
    assert got.best == p["best"]
    # (x, z) rows: the same cells.
    xz = swivel.placement_cells(study, cells[:, [0, 2]], threads=2)
    assert xz["score"].tobytes() == got["score"].tobytes()
    # Any subset, any order: the same cell values.
    idx = np.array([7, 3, 12, 0])
    sub = swivel.placement_cells(study, cells[idx])
    assert sub["score"].tobytes() == got["score"][idx].tobytes()
    df = got.to_pandas()
    assert list(df.columns[:4]) == ["x_m", "y_m", "z_m", "yaw"] and len(df) == len(cells)


def test_yaw_turns_the_path(study):
    # A half turn about the vertical through the first point maps the line along +y onto -y; a
    # full turn is the identity up to rounding.
    c = study.placement_grid_cells()[:6].copy()
    base = swivel.placement_cells(study, c)
    c[:, 3] = 2 * np.pi
    turned = swivel.placement_cells(study, c)
    assert (turned["planned"] == base["planned"]).all()
    ok = base["planned"]
    assert np.allclose(turned["score"][ok], base["score"][ok], rtol=1e-6)


def test_study_pickles_and_pandas(study, results):
    s2 = pickle.loads(pickle.dumps(study))
    assert s2.name == study.name and s2.text == study.text
    np.testing.assert_array_equal(s2.path, study.path)
    t = results.to_pandas()
    assert {"maps", "profile", "plan", "constant_plan", "placement", "best_plan"} <= set(t)
    assert len(t["best_plan"]) == len(study.s) and len(t["plan"]) == len(results.plan["gc"])
    assert t["best_plan"]["clearance_m"].min() > 0 and t["best_plan"]["closest_pair"].str.contains(" - ").all()


def test_shipped_study_names_and_errors(tmp_path):
    st = swivel.load_study("seed001")
    assert st.name == "seed001_pose" and st.configurations == list(range(8))
    with pytest.raises(ValueError):
        swivel.run_study(st, threads=0)
    with pytest.raises(ValueError):
        swivel.placement_cells(st, np.zeros((3, 3)))
    with pytest.raises(ValueError):
        swivel.placement_cells(st, [[np.nan, 0.0]])


def test_export_plan_equals_the_clis_export(study_file, results, tmp_path):
    """export_plan writes byte for byte the files of `swivel study --export` (one library function)."""
    out = swivel.export_plan(results, directory=tmp_path / "py")
    assert sorted(out["files"]) == ["sunrise_frames.csv", "sunrise_frames.json", "trajectory.csv", "trajectory_ros.yaml"]
    assert out["max_speed_ratio"] <= 1.0 + 1e-12
    run_cli("study", study_file, "-o", tmp_path / "cli", "--export", "trajectory,ros,sunrise")
    for name, text in out["files"].items():
        assert (tmp_path / "py" / name).read_text() == text
        assert (tmp_path / "cli" / name).read_text() == text, name
    with pytest.raises(ValueError, match=r"^formats: unknown format 'fog' \(allowed: trajectory, ros, sunrise\)$"):
        swivel.export_plan(results, "fog")
