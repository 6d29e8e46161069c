"""Errors raised for bad input: each names the field path, the value and what was expected."""

from __future__ import annotations

from pydantic import ValidationError


class CaseError(ValueError):
    """A case (or a command-line value) that cannot be used; ``messages`` lists every problem."""

    def __init__(self, messages: list[str] | str, source: str | None = None):
        self.messages = [messages] if isinstance(messages, str) else list(messages)
        self.source = source
        head = f"{source}: " if source else ""
        super().__init__(head + "; ".join(self.messages))


_BRANCH_PREFIXES = (
    "literal[",
    "function-",
    "list[",
    "dict[",
    "tagged-union",
    "union[",
    "constrained-",
    "lax-or-strict",
    "json-or-python",
    "nullable[",
)
_BRANCH_TAGS = {
    "herschel-bulkley",
    "power-law",
    "bingham",
    "newtonian",
    "float",
    "int",
    "str",
    "bool",
    "none",
    "is-instance",
    "chain",
}


def _is_branch(part: str) -> bool:
    """A location part that names a union branch or a validator, not a field."""
    return (
        part in _BRANCH_TAGS
        or part[:1].isupper()
        or part.startswith(_BRANCH_PREFIXES)
        or "[" in part
    )


def field_path(loc: tuple) -> str:
    """``('string', 2, 'id')`` → ``string[2].id`` (union branch names left out)."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif not _is_branch(str(part)):
            out += f".{part}" if out else str(part)
    return out


def format_validation_error(error: ValidationError) -> list[str]:
    """One readable line per bad field: ``path: value — what was expected``.

    The branches of a union that all reject one value are joined into one line with "or".
    """
    items = error.errors(include_url=False)
    paths = [field_path(tuple(item.get("loc", ()))) for item in items]
    grouped: dict[tuple[str, str], list[str]] = {}
    plain: list[str] = []
    for item, path in zip(items, paths, strict=True):
        value = item.get("input")
        # a union whose other branch went deeper: the shallow "wrong type" line is noise
        deeper = any(p != path and p.startswith((path + ".", path + "[")) for p in paths)
        if deeper and isinstance(value, dict | list):
            continue
        message = str(item.get("msg", "invalid"))
        for prefix in ("Value error, ", "Assertion failed, "):
            if message.startswith(prefix):
                message = message[len(prefix) :]
        kind = item.get("type", "")
        if kind == "extra_forbidden":
            from .suggest import suggestion

            near = suggestion(tuple(item.get("loc", ())))
            hint = (
                f"did you mean `{near}`?" if near else "check the spelling against docs/casefile.md"
            )
            plain.append(f"{path}: unknown key (value {value!r}); {hint}")
        elif kind == "missing":
            plain.append(f"{path}: missing; this field is required")
        elif kind == "value_error" and ":" in message.split(" ")[0]:
            # the message starts with a sub-field name, e.g. "id: 0.25 m is not smaller ..."
            sub, rest = message.split(":", 1)
            plain.append(f"{path}.{sub}: {rest.strip()}" if path else f"{sub}: {rest.strip()}")
        elif kind == "value_error":
            plain.append(f"{path}: {message}" if path else message)
        else:
            shown = repr(value if not isinstance(value, dict | list) else type(value).__name__)
            expected = message.lower().replace("input should be", "expected")
            grouped.setdefault((path, shown), []).append(expected)
    lines = list(dict.fromkeys(plain))
    for (path, shown), expectations in grouped.items():
        joined = expectations[0]
        for extra in expectations[1:]:
            joined += " or " + extra.removeprefix("expected ")
        lines.append(f"{path}: {shown} — {joined}")
    return lines
