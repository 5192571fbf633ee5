"""The exceptions dexplan raises. Every error dexplan raises on purpose is a dexplan.Error; its message says what
went wrong, where, and what to do about it, as the command line's do."""


class Error(Exception):
    """Base class of dexplan's errors. `kind` names the C++ error kind (for example "config error")."""

    def __init__(self, message, kind=None):
        super().__init__(message)
        self.message = message
        self.kind = kind


class InputError(Error):
    """Invalid input: a file that cannot be read, a bad argument, an impossible task."""


class ConfigError(InputError, ValueError):
    """A bad key, type or value in a task file, a task dict or overrides.

    `file`, `line` and `column` say where (line 0 when unknown: "<overrides>" for load_task's overrides, "<dict>"
    for Task.from_dict); `problem` is the message without the location."""

    def __init__(self, message, file=None, line=0, column=0, problem=None, kind="config error"):
        super().__init__(message, kind)
        self.file = file
        self.line = line
        self.column = column
        self.problem = problem if problem is not None else message


class PluginError(Error):
    """A plugin could not be found, loaded, trusted or used (see dexplan.plugins() for what is there)."""


class PlanningError(Error, RuntimeError):
    """Planning failed for a reason that is not the input's: a plugin broke its contract, or a plan failed its
    own verification (a planner bug, to report with the task and seed). A search that finds no plan is not an
    error: it returns a Plan with found == False and its diagnosis."""
