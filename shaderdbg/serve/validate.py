"""What a request may carry, checked before anything reaches the render worker: a JSON body's size, nesting
and numbers, every field's type and range, and no NUL byte in any text (a path with one makes the OS refuse).

A field that breaks a rule is a ``UsageError`` naming the field: the server answers 400 with its one line.
"""

from __future__ import annotations

import json
import math

from ..errors import UsageError

#: the most bytes of a JSON request body
BODY_LIMIT = 1 << 20
#: the deepest a request body may nest (the API's own bodies nest 2 deep: {"set": {"name": "value"}})
MAX_DEPTH = 8
#: the longest text field (a variable may be an expression), and how many entries a name table may have
MAX_TEXT, MAX_NAMES = 4096, 512
#: pixel coordinates, line numbers, hit and component numbers: at most this
MAX_INT = 1 << 16


def content_length(headers) -> int:
    """The request's declared Content-Length (0 when absent).

    Raises:
        UsageError: not a whole number of bytes.
    """
    declared = headers.get("content-length")
    if declared is None or declared == "":
        return 0
    if not declared.isdigit():
        raise UsageError(f"Content-Length '{declared[:40]}' is not a number of bytes.")
    return int(declared)


def body(raw: bytes) -> dict:
    """A request body as a JSON object: parsed without NaN or infinities, nested at most ``MAX_DEPTH``
    deep, no NUL byte in a key or a string.

    Raises:
        UsageError: not JSON, not an object, nested too deep, a number out of range or a NUL byte.
    """
    try:
        doc = json.loads(raw or b"{}", parse_constant=_no_constant, parse_float=_finite)
    except RecursionError:
        raise UsageError(f"the request nests deeper than {MAX_DEPTH} levels.") from None
    except UnicodeDecodeError:
        raise UsageError("the request is not UTF-8 JSON.") from None
    except ValueError as e:     # json.JSONDecodeError, or a number refused by the hooks
        raise UsageError(f"the request is not JSON: {str(e).splitlines()[0]}") from None
    if not isinstance(doc, dict):
        raise UsageError("the request must be a JSON object.")
    _walk(doc)
    return doc


def _no_constant(name: str):
    raise ValueError(f"{name} is not a JSON number")


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text[:40]} is out of a float's range")
    return value


def _walk(doc) -> None:
    """Depth and NUL bytes, without recursion (a deep body must not be the server's stack)."""
    stack = [(doc, 1, "the request")]
    while stack:
        value, depth, where = stack.pop()
        if depth > MAX_DEPTH:
            raise UsageError(f"the request nests deeper than {MAX_DEPTH} levels.")
        if isinstance(value, dict):
            for k, v in value.items():
                no_nul(k, f"a key of {where}")
                stack.append((v, depth + 1, f"'{k[:40]}'"))
        elif isinstance(value, list):
            stack.extend((v, depth + 1, where) for v in value)
        elif isinstance(value, str):
            no_nul(value, where)


def no_nul(text: str, field: str) -> str:
    """`text`, refused when it holds a NUL byte.

    Raises:
        UsageError: naming `field`.
    """
    if "\0" in text:
        raise UsageError(f"{field} holds a NUL byte.")
    return text


def text(doc: dict, key: str, *, required: bool = False, blank: bool = True) -> str | None:
    """A text field: a string of at most ``MAX_TEXT`` characters (None or "" when absent, unless required).

    Raises:
        UsageError: not a string, too long, blank where it may not be, or missing where required.
    """
    value = doc.get(key)
    if value is None:
        if required:
            raise UsageError(f"'{key}' is missing: give it as a string.")
        return None
    if not isinstance(value, str):
        raise UsageError(f"'{key}' must be a string, not {_kind(value)}.")
    if len(value) > MAX_TEXT:
        raise UsageError(f"'{key}' is {len(value)} characters long: at most {MAX_TEXT}.")
    if not blank and not value.strip():
        raise UsageError(f"'{key}' is blank.")
    return no_nul(value, f"'{key}'")


def integer(doc: dict, key: str, *, low: int = 0, high: int = MAX_INT, required: bool = False,
            default: int | None = None) -> int | None:
    """A whole-number field in [low, high] (a float with no fraction counts; a bool does not).

    Raises:
        UsageError: not a whole number, out of range, or missing where required.
    """
    value = doc.get(key)
    if value is None:
        if required:
            raise UsageError(f"'{key}' is missing: give it as a whole number.")
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            (isinstance(value, float) and not value.is_integer()):
        raise UsageError(f"'{key}' must be a whole number, not {_kind(value)}.")
    if not low <= value <= high:
        raise UsageError(f"'{key}' is {value:g}: it must be {low} to {high}.")
    return int(value)


def names(doc: dict, key: str) -> dict[str, str]:
    """A table of names to text values (``set``, ``vary``, ``textures``), blank values left out.

    Raises:
        UsageError: not an object of strings, or too many or too long entries.
    """
    value = doc.get(key)
    if value is None:
        return {}
    if not isinstance(value, dict) or not all(isinstance(v, str) for v in value.values()):
        raise UsageError(f"'{key}' must map names to strings.")
    if len(value) > MAX_NAMES:
        raise UsageError(f"'{key}' has {len(value)} entries: at most {MAX_NAMES}.")
    for k, v in value.items():
        if len(k) > MAX_TEXT or len(v) > MAX_TEXT:
            raise UsageError(f"an entry of '{key}' is longer than {MAX_TEXT} characters.")
        no_nul(k, f"a name in '{key}'")
        no_nul(v, f"'{key}.{k[:40]}'")
    return {k: v for k, v in value.items() if v.strip()}


def _kind(value) -> str:
    return {dict: "an object", list: "a list", str: "a string", bool: "true/false", int: "a number",
            float: "a number"}.get(type(value), type(value).__name__)
