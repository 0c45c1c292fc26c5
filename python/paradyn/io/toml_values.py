"""Checks of the values of a parsed TOML document, shared by the readers
of config files (:mod:`paradyn.io.config`) and study files
(:mod:`paradyn.study.spec`): one wording for a wrong type, a value out of
range or an unknown key, each naming its dotted key."""

import datetime
import difflib
import json
import re

from ..arrays import real_number


class InvalidValue(Exception):
    """A problem in a parsed document, naming its key; the reader prefixes the file."""


def checked_table(path, value):
    """`value`, checked to be a table."""
    if not isinstance(value, dict):
        raise InvalidValue(f"{path}: expected a table, got {describe(value)}")
    return value


def checked_number(dotted, value):
    """Return `value` as a finite float, or raise InvalidValue naming `dotted`
    (`mass = true` is a mistake, not 1 kg)."""
    return real_number(dotted, value, InvalidValue, describe=describe)


def unknown_key(table, key, value, known):
    """Message for an unknown `key` in `table` ("" for the top level), whose `known` names are allowed."""
    # A quoted TOML key may hold any character, newlines included.
    if not re.fullmatch(r"[A-Za-z0-9_-]+", key):
        key = json.dumps(key, ensure_ascii=False)
    dotted = f"{table}.{key}" if table else key
    what = "table" if isinstance(value, dict) else "key"
    close = difflib.get_close_matches(key, list(known), n=1)
    hint = f" (did you mean {table + '.' if table else ''}{close[0]}?)" if close else ""
    return f"{dotted}: unknown {what}{hint}"


def describe(value):
    """Name the TOML type of `value`, with the value itself when short."""
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        kind, text = ("integer" if isinstance(value, int) else "float"), repr(value)
    elif isinstance(value, str):
        kind, text = "string", json.dumps(value, ensure_ascii=False)
    elif isinstance(value, list):
        return f"array of {len(value)} item{'' if len(value) == 1 else 's'}"
    elif isinstance(value, dict):
        return "table"
    elif isinstance(value, datetime.datetime):
        kind, text = "date-time", value.isoformat()
    elif isinstance(value, datetime.date):
        kind, text = "date", value.isoformat()
    else:
        kind, text = "time", value.isoformat()
    return f"{kind} {text if len(text) <= 40 else text[:37] + '...'}"
