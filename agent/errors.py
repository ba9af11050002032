"""The one exception family of minidiarc.

Every failure a user can cause or meet is a subclass of :class:`MinidiarcError`, carrying structured
attributes (what was found, what was expected, where) so that the CLI, the REPL and the language
generator can each render it their own way. Messages name the bad value, the expectation and the place.
"""

from __future__ import annotations

import difflib


class MinidiarcError(Exception):
    """Root of every error minidiarc raises on purpose."""


# --- text and files -------------------------------------------------------------------------------

class FormulaSyntaxError(MinidiarcError, ValueError):
    """A term or formula text is not in the canonical form."""

    def __init__(self, text: str, column: int, expected: str, found: str):
        self.text, self.column, self.expected, self.found = text, column, expected, found
        caret = " " * max(column - 1, 0) + "^"
        super().__init__(
            f"cannot parse {text!r} at column {column}: expected {expected}, found {found}\n  {text}\n  {caret}")


class ScriptFileError(MinidiarcError):
    """A script, types or transcript file is malformed; names the file and line."""

    def __init__(self, path: str, line: int | None, problem: str):
        self.path, self.line, self.problem = path, line, problem
        where = f"{path}:{line}" if line else str(path)
        super().__init__(f"{where}: {problem}")


# --- types and scripts ----------------------------------------------------------------------------

class TypeCheckError(MinidiarcError):
    """An argument, constant or condition does not fit the declared types."""


class ArgumentTypeError(TypeCheckError):
    """A step's argument has the wrong type."""

    def __init__(self, step: str, index: int, argument: str, expected: str, actual: str, script: str = ""):
        self.step, self.index, self.argument = step, index, argument
        self.expected, self.actual, self.script = expected, actual, script
        where = f" in {script}" if script else ""
        super().__init__(
            f"step {step}{where}: argument {index + 1} ({argument}) must be of type {expected}, "
            f"but it is of type {actual}")


class ArityError(TypeCheckError):
    """A step or condition has the wrong number of arguments."""

    def __init__(self, what: str, name: str, expected: int, actual: int, script: str = ""):
        self.what, self.name, self.expected, self.actual, self.script = what, name, expected, actual, script
        where = f" in {script}" if script else ""
        super().__init__(f"{what} {name}{where} takes {expected} argument(s), but {actual} were given")


class UnknownNameError(TypeCheckError):
    """A type, constant, predicate or action name is not declared."""

    def __init__(self, kind: str, name: str, known: tuple[str, ...] = (), where: str = ""):
        self.kind, self.name, self.known, self.where = kind, name, tuple(known), where
        hint = ""
        if known:
            close = difflib.get_close_matches(name, known, n=3)
            if close:
                hint = f" (did you mean {', '.join(close)}?)"
        loc = f" in {where}" if where else ""
        super().__init__(f"unknown {kind} {name!r}{loc}{hint}")


class ScriptError(MinidiarcError):
    """An action script value would be invalid (duplicate parameter, a primitive with steps, ...)."""


# --- modifications --------------------------------------------------------------------------------

class ModificationError(MinidiarcError):
    """A modification could not be made; the store is unchanged."""


class MalformedModificationError(ModificationError):
    """A modifyAction predicate is not of one of the accepted forms."""


class NoMatchError(ModificationError):
    """Nothing in the script matches the step or condition the modification names."""

    def __init__(self, what: str, wanted: str, script: str, candidates: tuple[str, ...] = ()):
        self.what, self.wanted, self.script, self.candidates = what, wanted, script, tuple(candidates)
        listed = f"; it has: {', '.join(candidates)}" if candidates else "; it has none"
        super().__init__(f"no {what} of {script} matches {wanted}{listed}")


class UnknownActionError(ModificationError):
    """The script to modify (or to base a new one on) is not known."""

    def __init__(self, name: str, known: tuple[str, ...] = ()):
        self.name, self.known = name, tuple(known)
        super().__init__(str(UnknownNameError("action", name, known)))


# --- store ----------------------------------------------------------------------------------------

class StoreError(MinidiarcError):
    """The script store on disk cannot be read or written as asked."""


class StoreLockedError(StoreError):
    """Another process holds the store open for writing."""


class NotFoundError(StoreError, KeyError):
    """No script (or version) of that name in the store."""

    def __str__(self) -> str:  # KeyError quotes its message; we do not want that
        return str(self.args[0]) if self.args else "not found"


# --- bus ------------------------------------------------------------------------------------------

class BusError(MinidiarcError):
    """The zenoh bus could not be opened, or a message could not be sent or understood."""


class BusConfigError(BusError):
    """A zenoh configuration is not acceptable (for example, not loopback-only where that is required)."""


class MessageError(BusError):
    """A bus message is malformed: not JSON, wrong version, missing or ill-typed fields."""


class BusTimeoutError(BusError, TimeoutError):
    """No reply came before the deadline; usually the component is gone or busy."""

    def __init__(self, key: str, timeout: float):
        self.key, self.timeout = key, timeout
        super().__init__(f"no reply on {key} within {timeout:g} s")


class RemoteError(BusError):
    """The component that answered reported an error; ``kind`` names its exception class."""

    def __init__(self, kind: str, message: str, key: str = ""):
        self.kind, self.message, self.key = kind, message, key
        super().__init__(f"{kind}: {message}" + (f" (from {key})" if key else ""))


# --- simulation -----------------------------------------------------------------------------------

class SimulationError(MinidiarcError):
    """The simulated body or scene could not be built or driven (not a primitive's ordinary failure)."""


# --- language -------------------------------------------------------------------------------------

class LanguageError(MinidiarcError):
    """Language in or out went wrong."""


class NotUnderstoodError(LanguageError):
    """An utterance could not be understood; says where understanding stopped and what might be meant."""

    def __init__(self, text: str, reason: str, word: str | None = None, position: int | None = None,
                 suggestion: str | None = None):
        self.text, self.reason, self.word, self.position, self.suggestion = text, reason, word, position, suggestion
        msg = reason
        if suggestion:
            msg += f" Did you mean {suggestion!r}?"
        super().__init__(msg)


# --- planning -------------------------------------------------------------------------------------

class PlanningError(MinidiarcError):
    """A planner could not be asked, or could not answer (not a goal that simply has no plan)."""


class PlannerUnavailableError(PlanningError):
    """The planning engine the configuration names is not installed."""

    def __init__(self, engine: str, installed: tuple[str, ...] = ()):
        self.engine, self.installed = engine, tuple(installed)
        have = f"; installed: {', '.join(self.installed)}" if self.installed else ""
        super().__init__(f"the planner {engine!r} is not installed{have}")


class PlannerTimeoutError(PlanningError):
    """The planner found no answer within the configured time."""

    def __init__(self, engine: str, seconds: float):
        self.engine, self.seconds = engine, seconds
        super().__init__(f"the planner {engine!r} found no answer within {seconds:g} s")


class PlannerFailedError(PlanningError):
    """The planner stopped with an error of its own."""

    def __init__(self, engine: str, detail: str):
        self.engine, self.detail = engine, detail
        super().__init__(f"the planner {engine!r} stopped with an error: {detail}")
