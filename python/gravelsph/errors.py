"""The errors of reading a run folder."""


class NotARunError(ValueError):
    """The path is not a folder that `gravelsph run` wrote."""


class MissingFileError(FileNotFoundError):
    """A file that the run should have, or that its snapshot index lists, is not there."""
