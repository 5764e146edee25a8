"""The catenary, RAOs, metrics, sweeps, the renderer and the light import."""

import json
import subprocess
import sys

import numpy as np
import pytest

import towsim
from conftest import SHORT


def test_catenary_is_the_cli_catenary(cli):
    args = dict(span_x=26.0, span_z=15.0, length=26.5, stiffness=10000, mass_per_length=0.02)
    r = cli("catenary", "--span-x", 26, "--span-z", 15, "--length", 26.5, "--stiffness", 10000,
            "--mass-per-length", 0.02, "--json")
    want = json.loads(r.stdout)
    got = towsim.catenary(**args)
    for k in ("force_top_N", "force_bottom_N"):
        assert ["%.9g" % v for v in got[k]] == ["%.9g" % v for v in want[k]]
    assert "%.9g" % got["tension_top_N"] == "%.9g" % want["tension_top_N"]
    shape = towsim.catenary(**args, shape=11)["shape"]
    assert shape.shape == (11, 4)
    np.testing.assert_allclose(shape[-1, 1:3], [26.0, 15.0], atol=1e-9)


def test_catenary_bad_input():
    with pytest.raises(ValueError, match="unstretched_length_m"):
        towsim.catenary(10, 1, -1, 10000, 0.02)
    with pytest.raises(ValueError, match="shape"):
        towsim.catenary(10, 1, 11, 10000, 0.02, shape=1)


def test_rao_table(scene_path):
    t = towsim.rao(scene_path, [4.0, 6.0], settle_cycles=6, measure_cycles=3)
    assert list(t["period_s"]) == [4.0, 6.0] and t["ok"].all()
    assert (t["heave_rao"] > 0).all()
    with pytest.raises(ValueError):
        towsim.rao(scene_path, [4.0], body="rudder")


def test_sweep_gives_each_case_its_run(scene_path):
    cases = [{"waves.height": 0.3}, {"waves.height": 0.8}]
    table = towsim.sweep(scene_path, cases, set=SHORT, jobs=2)
    assert list(table["waves.height"]) == [0.3, 0.8]
    assert table["complete"].all()
    for i, c in enumerate(cases):
        r = towsim.run(scene_path, set={**SHORT, **c})
        assert table["stage_1.vehicle_z_m.mean"][i] == r.summary["stages"][1]["vehicle_z_m"]["mean"]
        m = towsim.metrics(towsim.Scene.load(scene_path, set={**SHORT, **c}), r)
        assert table["iae_ms"][i] == m["iae_ms"]
    with pytest.raises(towsim.SceneError, match="case 1"):
        towsim.sweep(scene_path, [{"waves.height": 0.3}, {"waves.hieght": 1}], set=SHORT)


def test_import_does_not_load_osmesa_and_a_renderer_does(scene_path, tmp_path):
    code = ("import sys, towsim; assert 'towsim._render' not in sys.modules; "
            "assert not any('OSMesa' in l for l in open('/proc/self/maps')); print('ok')")
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout.strip() == "ok"
    sim = towsim.Simulation(scene_path, set=SHORT)
    r = towsim.Renderer(sim.scene, 128, 80, camera="side")
    img = r.render(sim)
    assert img.shape == (80, 128, 3)
    assert np.array_equal(r.render(sim.sample()), img)  # the same frame from the sample
    towsim.write_png(img, tmp_path / "f.png")
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="camera"):
        towsim.Renderer(sim.scene, camera="top")
