"""towsim.sweep: many runs of one scene, each case's overrides on top, in parallel processes,
gathered into a pandas DataFrame of their summaries."""

import concurrent.futures
import multiprocessing
import os

from ._analysis import metrics
from ._errors import SceneError
from ._overrides import overrides as to_overrides
from ._run import run
from ._scene import Scene, as_scene


def _flatten_summary(summary):
    """summary.json as one row: the top level's numbers, and each stage's statistics as
    ``<stage>.<quantity>.<statistic>`` (e.g. ``stage_1.vehicle_z_m.mean``)."""
    row = {}
    for k in ("simulated_s", "encounter_period_s", "ship_equilibrium_z_m"):
        row[k] = summary.get(k)
    for stage in summary.get("stages", []):
        name = stage["name"]
        for key, value in stage.items():
            if key == "name":
                continue
            if isinstance(value, dict):
                for stat, v in value.items():
                    row[f"{name}.{key}.{stat}"] = v
            elif isinstance(value, list):
                row[f"{name}.{key}"] = tuple(value)
            else:
                row[f"{name}.{key}"] = value
    return row


def _run_case(scene_yaml, source, case_sets):
    # In a worker process: the base scene as YAML (every case starts from the same text).
    scene = Scene._from_yaml(scene_yaml, source, case_sets)
    result = run(scene)
    row = {"complete": result.complete, "message": result.message}
    row.update(metrics(scene, result))
    row.update(_flatten_summary(result.summary))
    return row


def sweep(scene, cases, set=None, jobs=None):
    """Runs ``scene`` once per case and returns a pandas DataFrame, one row per case.

    ``cases`` is a list of overrides, each as ``set=`` takes them (a dict ``{"waves.height":
    1.0}`` or ``"key=value"`` strings). ``set=`` applies to every case. Every case is checked
    before anything runs (SceneError naming the case). The cases run in ``jobs`` processes
    (default: the CPUs this process may use). The columns: the cases' keys (their values as
    given), ``complete``, ``message``, the metrics of cases.csv (``towsim sweep``) and the
    summary flattened (``stage_1.vehicle_z_m.mean``, ...).
    """
    import pandas

    base = as_scene(scene, set)
    base_yaml = base.to_yaml()
    cases = list(cases)
    case_sets = [to_overrides(c) for c in cases]
    # The values as given, for the table: a dict case's own values, else the YAML text.
    shown = [dict(c) if isinstance(c, dict) else dict(s) for c, s in zip(cases, case_sets)]
    for i, sets in enumerate(case_sets):
        try:
            Scene._from_yaml(base_yaml, f"{base.source} (case {i})", sets)
        except SceneError as e:
            raise SceneError(f"case {i}: {e}", file=e.file, line=e.line, column=e.column,
                             key=e.key, message=e.message) from None
    if jobs is None:
        jobs = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    jobs = max(1, min(int(jobs), len(case_sets) or 1))
    rows = [None] * len(case_sets)
    if jobs == 1:
        for i, sets in enumerate(case_sets):
            rows[i] = _run_case(base_yaml, base.source, sets)
    else:
        # spawn: a fresh interpreter per worker, never a fork of a process with threads.
        ctx = multiprocessing.get_context("spawn")
        with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
            futures = {pool.submit(_run_case, base_yaml, base.source, sets): i
                       for i, sets in enumerate(case_sets)}
            for f in concurrent.futures.as_completed(futures):
                rows[futures[f]] = f.result()
    keys = []
    for given in shown:
        for k in given:
            if k not in keys:
                keys.append(k)
    table = []
    for given, row in zip(shown, rows):
        table.append({**{k: given.get(k) for k in keys}, **row})
    return pandas.DataFrame(table)
