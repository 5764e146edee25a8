"""towsim.run and its result."""

import json
import os

from . import _core
from ._scene import as_scene


class RunResult:
    """A run's results, as ``towsim run`` writes them.

    - ``timeseries``: dict of the CSV's column names (towsim.COLUMNS, in order) to numpy arrays
    - ``summary``: summary.json as a dict
    - ``scene``: the scene as run (YAML text, scene.yaml)
    - ``complete``/``message``: whether it ran to the end, and why not
    """

    def __init__(self, raw):
        self.timeseries = raw["timeseries"]
        self.summary_json = raw["summary_json"]
        self.summary = json.loads(self.summary_json)
        self.scene = raw["scene_yaml"]
        self.complete = raw["complete"]
        self.message = raw["message"]

    def to_pandas(self):
        """The time series as a pandas DataFrame, one column per CSV column."""
        import pandas

        return pandas.DataFrame(self.timeseries)

    def __len__(self):
        return len(self.timeseries["t_s"])

    def __repr__(self):
        state = "complete" if self.complete else f"stopped: {self.message}"
        return f"<towsim.RunResult {self.summary['scene']!r}: {len(self)} rows, {state}>"


def run(scene, set=None, out=None):
    """Runs a scene (a towsim.Scene or a path) to its duration and returns a RunResult.

    Without ``out`` the run stays in memory, at full precision. With ``out`` it is ``towsim run
    SCENE --out OUT``: the CLI's files are written (timeseries.csv, summary.json, scene.yaml,
    cable_nodes.csv for the lumped cable) and the result is read back from them. The GIL is
    released while it runs, so threads run scenes in parallel. A run that stops on numerical
    trouble returns with ``complete`` False and the reason in ``message`` (as summary.json);
    Ctrl-C stops it with KeyboardInterrupt.
    """
    s = as_scene(scene, set)
    return RunResult(_core._run(s, "" if out is None else os.fspath(out)))
