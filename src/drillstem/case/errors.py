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


def field_path(loc: tuple) -> str:
    """``('string', 2, 'id')`` → ``string[2].id``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            # discriminated unions and unions add the branch's name: skip those
            if part in {"herschel-bulkley", "power-law", "bingham", "newtonian"}:
                continue
            if "[" in str(part) or "function-" in str(part) or str(part).startswith(("list", "dict")):
                continue
            out += f".{part}" if out else str(part)
    return out


def format_validation_error(error: ValidationError) -> list[str]:
    """One readable line per pydantic error: ``path: value — what was expected``."""
    lines = []
    seen = set()
    for item in error.errors(include_url=False):
        path = field_path(tuple(item.get("loc", ())))
        message = str(item.get("msg", "invalid"))
        for prefix in ("Value error, ", "Assertion failed, "):
            if message.startswith(prefix):
                message = message[len(prefix) :]
        kind = item.get("type", "")
        value = item.get("input")
        if kind == "extra_forbidden":
            line = f"{path}: unknown key (value {value!r}); check the spelling against CASEFILE.md"
        elif kind == "missing":
            line = f"{path}: missing; this field is required"
        elif kind == "value_error" and ": " in message.split(" ")[0] + " ":
            # the message already starts with a sub-field name, e.g. "id: 0.25 m is not ..."
            sub = message.split(":", 1)[0]
            rest = message.split(":", 1)[1].strip()
            line = f"{path}.{sub}: {rest}" if path else f"{sub}: {rest}"
        elif kind == "value_error":
            line = f"{path}: {message}" if path else message
        else:
            shown = value if not isinstance(value, dict | list) else type(value).__name__
            expected = message.lower().replace("input should be", "expected")
            line = f"{path}: {shown!r} — {expected}"
        if line not in seen:
            seen.add(line)
            lines.append(line)
    return lines
