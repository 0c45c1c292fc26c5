"""Write a parsed TOML document (what :mod:`tomllib` gives) back as TOML text
with tomlkit under a comment header: ``tomllib.loads(dumps(document)) ==
document``. tomlkit writes a vector or a matrix on one line, as a config's
author does (tomli-w gives every element its own line: 17 lines for an
inertia matrix)."""

import tomlkit


def dumps(document, header=()):
    """`document` as TOML text.

    Parameters
    ----------
    document : dict
        Strings, booleans, integers, floats, dates and times, arrays and
        tables, as :mod:`tomllib` gives them.
    header : sequence of str, optional
        Comment lines at the top (without ``#``).

    Returns
    -------
    str
    """
    comment = "".join(f"# {line}".rstrip() + "\n" for line in header)
    return comment + ("\n" if comment else "") + tomlkit.dumps(document)
