"""The catenary solve, the RAO tool and run metrics."""

import numpy as np

from . import _core
from ._scene import as_scene

STANDARD_GRAVITY = 9.80665


def catenary(span_x, span_z, length, stiffness, mass_per_length, gravity=STANDARD_GRAVITY,
             shape=0):
    """The elastic catenary alone, as ``towsim catenary``: bottom end at the origin, top end at
    (span_x, span_z) [m], z up; unstretched ``length`` [m], ``stiffness`` k [N/m] (EA = k L),
    ``mass_per_length`` [kg/m]. Returns a dict: force_top_N, force_bottom_N (x, z), tension_top_N,
    tension_bottom_N, horizontal_tension_N, vertical_force_bottom_N, iterations, residual_m, and
    with ``shape`` >= 2 an array of shape (shape, 4): s_m, x_m, z_m, tension_N from the bottom
    end. ValueError for bad parameters (naming the field); SimulationError if it does not
    converge."""
    return _core._catenary(float(span_x), float(span_z), float(length), float(stiffness),
                           float(mass_per_length), float(gravity), int(shape))


def rao(scene, periods, body="ship", set=None, settle_cycles=20, measure_cycles=10,
        as_frame=True):
    """Heave and pitch RAOs of ``body`` ("ship" or "vehicle") from time-domain runs of the
    scene in regular waves of each period [s], as ``towsim rao`` (rao.csv's columns, without the
    reference table's). Returns a pandas DataFrame (a dict of arrays with ``as_frame=False``).
    The GIL is released while it runs."""
    d = _core._rao(as_scene(scene, set), [float(p) for p in np.atleast_1d(periods)], body,
                   float(settle_cycles), float(measure_cycles))
    if not as_frame:
        return d
    import pandas

    return pandas.DataFrame(d)


def metrics(scene, result):
    """The control metrics ``towsim sweep`` writes to cases.csv (iae_ms, itae_ms2, max_dev_pct
    and per controlled stage max_dev_pct, settling_s, overshoot_m, weight_travel_m, ...) of a
    RunResult (or a dict of its columns) of ``scene``."""
    ts = result.timeseries if hasattr(result, "timeseries") else result
    return _core._metrics(as_scene(scene), ts)
