"""mechlti's warning class: a result is returned, but something about it is doubtful."""

__all__ = ["MechltiWarning"]


class MechltiWarning(UserWarning):
    """A number was returned whose quality the warning's message qualifies (filter it with
    ``warnings.filterwarnings("error", category=mechlti.MechltiWarning)`` to make it fatal)."""
