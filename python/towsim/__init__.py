"""towsim: an underwater towed system (ship in waves, cable, towed vehicle with a PID-driven
shifting weight) on Bullet physics, from Python. docs/python.md.

    import towsim
    scene = towsim.Scene.load("scenes/paper_head_waves.yaml", set={"waves.height": 1.0})
    result = towsim.run(scene)                  # .timeseries, .summary, .scene, .to_pandas()
    sim = towsim.Simulation(scene)              # step(n), t_s, sample(), vehicle, ...
    env = towsim.DepthControlEnv(scene)         # reset/step/render, Gymnasium's shape
    table = towsim.sweep(scene, [{"waves.height": h} for h in (0.5, 1.0)])

Importing loads the simulation only; the off-screen renderer (OSMesa) loads with the first
towsim.Renderer or env.render().
"""

from ._core import BULLET_DOUBLE, COLUMNS, Body, BodyState, CableForces
from ._errors import SceneError, SimulationError
from ._scene import Scene
from ._run import RunResult, run
from ._simulation import Simulation
from ._analysis import catenary, metrics, rao
from ._sweep import sweep
from .env import Box, DepthControlEnv

__version__ = "0.1.0"

COLUMNS = tuple(COLUMNS)


def __getattr__(name):
    # towsim.Renderer / towsim.write_png without loading OSMesa at import.
    if name in ("Renderer", "write_png"):
        from . import rendering

        return getattr(rendering, name)
    raise AttributeError(f"module 'towsim' has no attribute {name!r}")


__all__ = ["COLUMNS", "Body", "BodyState", "Box", "CableForces", "DepthControlEnv", "Renderer",
           "RunResult", "Scene", "SceneError", "Simulation", "SimulationError", "catenary",
           "metrics", "rao", "run", "sweep", "write_png"]
