"""Reading case files: YAML (1.2 number rules), TOML or JSON, or a dict."""

from __future__ import annotations

import io
import json
import tomllib
from pathlib import Path
from typing import Any

from pydantic import ValidationError
from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from .errors import CaseError, format_validation_error
from .model import Case


def read_mapping(path: str | Path) -> dict[str, Any]:
    """Parse a YAML, TOML or JSON file into a plain mapping (YAML 1.2: ``100e3`` is a number)."""
    file = Path(path)
    if not file.exists():
        raise CaseError(f"case file {str(file)!r} does not exist")
    if not file.is_file():
        raise CaseError(f"case file {str(file)!r} is not a file")
    text = file.read_text(encoding="utf-8")
    suffix = file.suffix.lower()
    try:
        if suffix == ".toml":
            data = tomllib.loads(text)
        elif suffix == ".json":
            data = json.loads(text)
        else:
            yaml = YAML(typ="safe", pure=True)
            yaml.version = (1, 2)
            data = yaml.load(io.StringIO(text))
    except (YAMLError, tomllib.TOMLDecodeError, json.JSONDecodeError) as exc:
        raise CaseError(f"could not parse ({exc})", source=str(file)) from None
    if not isinstance(data, dict):
        found = "an empty file" if data is None else f"a {type(data).__name__}"
        raise CaseError(
            f"a case file holds a mapping of sections at its top, found {found}", source=str(file)
        )
    return data


def load_case(source: str | Path | dict[str, Any] | Case) -> Case:
    """Validate a case from a file path, a mapping, or pass a ``Case`` through.

    Raises ``CaseError`` listing every problem with its field path, value and what was expected.
    """
    if isinstance(source, Case):
        return source
    origin = None
    if isinstance(source, str | Path):
        origin = str(source)
        data = read_mapping(source)
        source_dir = Path(source).resolve().parent
    elif isinstance(source, dict):
        data = source
        source_dir = None
    else:
        raise CaseError(f"cannot read a case from a {type(source).__name__}")
    try:
        case = Case.model_validate(data)
    except ValidationError as exc:
        raise CaseError(format_validation_error(exc), source=origin) from None
    case._source_dir = source_dir
    return case
