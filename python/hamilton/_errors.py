"""The exceptions of libhamilton's Python API (raised by the C++ module).

A failed *step* is never an exception: step() and run() return results whose
``reason`` is the line the command line prints. Exceptions are for bad input
and misuse, with the same one-line message as ``multibody-sim``.
"""


class ModelError(ValueError):
    """Bad input a user can fix: an unknown body or joint name, a state of the
    wrong size, a non-positive step, a scheme that cannot run the model.
    The message names what to fix."""
    __module__ = "hamilton"


class ModelFileError(ModelError):
    """A model file could not be read or interpreted.

    ``str(e)`` is one line, ``FILE:LINE:COLUMN: FIELD: reason``, as the command
    line prints it; the parts are attributes.

    Attributes:
        file: the model file's path (or the label given to load_yaml_string).
        line: 1-based line, 0 when not known.
        column: 1-based column, 0 when not known.
        field: the field, e.g. ``bodies[2].mass``.
        reason: the message without its location.
    """
    __module__ = "hamilton"

    def __init__(self, message, file="", line=0, column=0, field="", reason=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column
        self.field = field
        self.reason = reason


class OutputError(OSError):
    """An output file could not be written."""
    __module__ = "hamilton"
