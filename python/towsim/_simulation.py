"""towsim.Simulation: the towed system stepped from Python."""

from . import _core
from ._run import RunResult
from ._scene import as_scene


class Simulation(_core.Simulation):
    """The world of a scene (a towsim.Scene or a path, with ``set=``), stepped from Python.

    ``step(n=1)`` advances n fixed steps of ``simulation.dt`` (SimulationError on numerical
    trouble); ``t_s``; ``sample()`` (a dict with the CSV's columns); ``ship``, ``vehicle``,
    ``weight`` (BodyState: position, orientation (w, x, y, z), velocity, angular_velocity, world
    frame, z up); ``cable_forces()`` (on_ship, on_vehicle [N]); ``cable_nodes()`` (the lumped
    cable's nodes as the planar cable_nodes.csv holds them, N x 2: x, z); ``cable_nodes3()`` (the
    same N x 3: x, y, z, x and y relative to the towing point, y = 0 in the planar model, as a
    6-DOF cable_nodes.csv holds them);
    ``set_weight_command(mps)`` with
    ``controller.mode: external``; ``result()``: what was stepped so far as a RunResult (the
    samples at the output interval, as ``towsim run`` takes them).
    """

    def __init__(self, scene, set=None):
        super().__init__(as_scene(scene, set))

    def result(self):
        return RunResult(self._result())

    def __repr__(self):
        return f"<towsim.Simulation {self.scene.name!r} at t = {self.t_s:.9g} s>"
