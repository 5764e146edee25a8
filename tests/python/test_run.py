"""towsim.run: the CLI's numbers, its files, and runs in parallel threads."""

import json
import math
import threading
import time

import numpy as np

import towsim
from conftest import SHORT, cli_sets


def csv_number(v):
    """A value as timeseries.csv prints it: printf's %.9g, nan as "nan"."""
    return "nan" if math.isnan(v) else "%.9g" % v


def test_arrays_printed_as_the_csv_prints_give_the_cli_csv(scene_path, cli, tmp_path):
    out = tmp_path / "cli"
    cli("run", scene_path, "--out", out, "--quiet", *cli_sets(SHORT))
    expected = (out / "timeseries.csv").read_text().splitlines()

    r = towsim.run(scene_path, set=SHORT)
    assert r.complete and r.message == ""
    assert list(r.timeseries) == list(towsim.COLUMNS) == expected[0].split(",")
    rows = zip(*(r.timeseries[c] for c in towsim.COLUMNS))
    got = [",".join(csv_number(v) for v in row) for row in rows]
    assert len(got) == len(expected) - 1 == 301  # 30 s at 0.1 s, with t = 0
    assert got == expected[1:]  # every character of every row
    assert r.summary == json.loads((out / "summary.json").read_text())
    assert r.summary_json == (out / "summary.json").read_text()
    assert r.scene == (out / "scene.yaml").read_text()


def test_out_writes_the_cli_files(scene_path, cli, tmp_path):
    cli("run", scene_path, "--out", tmp_path / "cli", "--quiet", *cli_sets(SHORT))
    r = towsim.run(scene_path, set=SHORT, out=tmp_path / "py")
    for name in ("timeseries.csv", "summary.json", "scene.yaml"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    mem = towsim.run(scene_path, set=SHORT)
    # Read back from the CSV: the in-memory values to its 9 significant digits.
    for c in towsim.COLUMNS:
        np.testing.assert_allclose(r.timeseries[c], mem.timeseries[c], rtol=1e-8, atol=1e-12)
    assert r.summary == mem.summary


def test_to_pandas_and_a_failed_run(scene_path):
    r = towsim.run(scene_path, set=SHORT)
    df = r.to_pandas()
    assert list(df.columns) == list(towsim.COLUMNS) and len(df) == 301
    assert df["t_s"].iloc[-1] == 30.0
    # A time step far too long for the stiff cable: the run stops, as summary.json says.
    bad = towsim.run(scene_path, set={**SHORT, "simulation.dt": 0.1, "controller.period": 0.1})
    assert not bad.complete and bad.summary["complete"] is False
    assert "simulation.dt" in bad.message and len(bad) < 301


def _cases():
    return [{**SHORT, "waves.height": h} for h in (0.3, 0.5, 0.8)]


def test_threads_give_the_serial_results(scene_path):
    scene = towsim.Scene.load(scene_path)
    serial = [towsim.run(scene, set=c) for c in _cases()]
    parallel = [None] * 3

    def work(i, c):
        parallel[i] = towsim.run(scene, set=c)

    threads = [threading.Thread(target=work, args=(i, c)) for i, c in enumerate(_cases())]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, parallel):
        assert a.summary == b.summary
        for c in towsim.COLUMNS:
            np.testing.assert_array_equal(a.timeseries[c], b.timeseries[c])
    assert serial[0].summary != serial[2].summary  # the cases do differ


def test_the_gil_is_released_while_a_run_runs(scene_path):
    # While a run goes on in a thread, this thread keeps running Python: the longest pause
    # between its loop turns stays far below the run's length (holding the GIL, the pause
    # would be the whole run).
    scene = towsim.Scene.load(scene_path, set={"simulation.duration": 150})
    scene.validate()  # the model is built before timing
    done = threading.Event()
    thread = threading.Thread(target=lambda: (towsim.run(scene), done.set()))
    t0 = time.perf_counter()
    thread.start()
    last, longest = time.perf_counter(), 0.0
    while not done.is_set():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    thread.join()
    length = time.perf_counter() - t0
    assert length > 0.05
    assert longest < 0.5 * length, (longest, length)
