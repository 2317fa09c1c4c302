"""Errors raised for bad input.

``InputError`` is the one exception type that means "the user gave us something
we cannot use". The command line turns it into one line on stderr and exit
status 2; any other exception escaping a command is a bug.
"""

from __future__ import annotations


class InputError(ValueError):
    """Bad input: names the file or argument (``source``) and what is wrong.

    Parameters
    ----------
    message : str
        What is wrong, in one line.
    source : str or path-like, optional
        The file or argument the problem is in; prefixed to the message.

    Attributes
    ----------
    source : str or None
    reason : str
        The message without the source.

    Examples
    --------
    >>> err = InputError("line 3: expected 3 coordinates", "arm.obj")
    >>> str(err), err.source, err.reason
    ('arm.obj: line 3: expected 3 coordinates', 'arm.obj', 'line 3: expected 3 coordinates')
    >>> isinstance(err, ValueError)
    True
    """

    def __init__(self, message: str, source=None):
        self.source = None if source is None else str(source)
        self.reason = message
        super().__init__(f"{self.source}: {message}" if self.source else message)


def with_source(err: InputError, source) -> InputError:
    """Return ``err`` re-labelled with ``source`` if it has none yet.

    Parameters
    ----------
    err : InputError
    source : str or path-like or None

    Returns
    -------
    InputError
        ``err`` itself when it already names a source (or ``source`` is None),
        else a new error with the same reason and ``source``.

    Examples
    --------
    >>> str(with_source(InputError("mesh has no faces"), "a.obj"))
    'a.obj: mesh has no faces'
    >>> str(with_source(InputError("bad", "b.obj"), "a.obj"))
    'b.obj: bad'
    """
    if err.source is None and source is not None:
        return InputError(err.reason, source)
    return err
