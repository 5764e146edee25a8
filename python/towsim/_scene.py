"""towsim.Scene: a scene read and checked exactly as the CLI reads it."""

import os

from . import _core
from ._overrides import overrides

Scene = _core.Scene


def _load(path, set=None):
    """Reads a scene file, applies ``set=`` overrides on top and checks every key as
    ``towsim run``/``towsim validate`` do. Raises towsim.SceneError (file, line, column, key,
    message) for a bad file, key, value or override."""
    return Scene._load(os.fspath(path), overrides(set))


def _from_yaml(text, set=None, name="<string>"):
    """A scene from YAML text; ``name`` stands for the file in error messages."""
    return Scene._from_yaml(text, name, overrides(set))


def _with_set(self, set):
    """A new scene: this one with more overrides on top, checked like the file."""
    return self._with_set(overrides(set))


def _repr(self):
    return f"<towsim.Scene {self.name!r} from {self.source!r}>"


Scene.load = staticmethod(_load)
Scene.from_yaml = staticmethod(_from_yaml)
Scene.with_set = _with_set
Scene.__repr__ = _repr
Scene.__doc__ = """A scene (docs/scene-keys.md): ``Scene.load(path, set={...})``,
``Scene.from_yaml(text)``, ``scene.with_set({...})``, ``scene.to_yaml()``, ``scene.validate()``;
read-only properties for what controllers and environments need (dt, duration,
output_interval, controller_mode, controller_period, controller_gains, soft_limit, schedule,
stages, weight_max_speed, weight_travel_limit, initial_depth, warnings)."""


def as_scene(scene_or_path, set=None):
    """A Scene from a Scene or a path, with ``set=`` applied."""
    if isinstance(scene_or_path, Scene):
        return scene_or_path.with_set(set) if set else scene_or_path
    if isinstance(scene_or_path, (str, os.PathLike)):
        return _load(scene_or_path, set)
    raise TypeError(f"expected a towsim.Scene or a scene file path, got "
                    f"{type(scene_or_path).__name__}")
