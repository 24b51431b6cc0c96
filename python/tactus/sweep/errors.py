"""The one error type of tactus.sweep's input checks."""


class SweepError(ValueError):
    """A sweep file, an option or an output folder is not usable; the message says what and why.
    The command line prints it and exits with status 2."""
