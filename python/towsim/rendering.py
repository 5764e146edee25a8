"""towsim.Renderer: pictures of a Simulation or a run's rows, drawn off-screen (OSMesa, no
display or GPU; docs/rendering.md). The OSMesa extension towsim._render is imported here, when
the first Renderer is made, never by ``import towsim``."""

import numpy as np

from ._core import COLUMNS
from ._scene import as_scene


class Renderer:
    """Draws the towed system of ``scene`` at ``width`` x ``height`` pixels from a ``camera``:
    "side" (the whole system, moving with the ship), "follow" (beside the vehicle) or "orbit".
    One OSMesa context: use one Renderer per thread."""

    def __init__(self, scene, width=640, height=360, camera="follow", overlay=True):
        from . import _render  # OSMesa and LLVM load here

        self.scene = as_scene(scene)
        self.width, self.height, self.camera, self.overlay = width, height, camera, overlay
        self._r = _render.Renderer(self.scene.to_yaml(), int(width), int(height), camera)

    def render(self, what, cable_nodes=None):
        """An RGB image (height x width x 3, uint8) of a towsim.Simulation now, or of a sample
        (a dict with the CSV's columns, or their values in towsim.COLUMNS order) with the lumped
        cable's nodes as cable_nodes.csv holds them (N x 2; None for the catenary)."""
        if hasattr(what, "sample_array"):
            values, nodes = what.sample_array(), what.cable_nodes()
        else:
            values = [what[c] for c in COLUMNS] if isinstance(what, dict) else what
            nodes = cable_nodes
        values = [float(v) for v in values]
        nodes = np.zeros((0, 2)) if nodes is None else np.ascontiguousarray(nodes, dtype=float)
        return self._r.render(values, nodes, self.overlay)

    def describe(self):
        """The OpenGL renderer and version OSMesa gives."""
        return self._r.describe()


def write_png(rgb, path):
    """Writes an RGB image (height x width x 3, uint8) as a PNG."""
    from . import _render

    _render.write_png(np.ascontiguousarray(rgb, dtype=np.uint8), str(path))
