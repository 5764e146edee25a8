"""The exceptions of the towsim package."""


class SceneError(ValueError):
    """A scene that cannot be used: a bad file, key, value or ``set=`` override.

    ``str(error)`` is the CLI's one-line message (``towsim`` prints it after ``towsim: ``).
    The parts are attributes: ``file`` (the scene's path, or ``"--set"`` for an override),
    ``line`` and ``column`` (1-based, or None where there is no place in a file), ``key`` (the
    dotted key path, or None for the whole file) and ``message`` (what is wrong, without the
    place).
    """

    def __init__(self, text, file=None, line=None, column=None, key=None, message=None):
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.key = key
        self.message = text if message is None else message


class SimulationError(RuntimeError):
    """A run stopped on numerical trouble; the text says what happened and which setting to
    change (as ``summary.json``'s message)."""
