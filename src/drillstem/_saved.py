"""Results saved to JSON and loaded back: ``result.to_json()`` and ``Class.from_json(text)``.

A saved result is one JSON object ``{"format": "drillstem-result", "version": 1, "type": …,
"result": …}`` holding every field of the result's dataclass (and of the dataclasses inside
it) as it was computed, in SI: loading it back gives an object whose ``to_dict()``, tables and
figures are those of the original. Fields whose names start with ``_`` or that are marked
``metadata={"saved": False}`` are a solver's working state (an assembled problem, a
factorisation) and are not saved; a loaded result has their
defaults, so what needs them (a further solve on the contact state) is not available from a
loaded result. Values a result computes on first use and keeps (cached properties) are saved
once computed; :meth:`Saved.to_json` computes them first by building the result's
``to_dict()``.

The encoding is plain JSON (no NaN): numpy arrays and scalars keep their dtype (and shape),
tuples stay tuples, dictionaries with keys other than text keep them, non-finite floats are
written as text. Only dataclasses of the ``drillstem`` package are loaded back (a file
cannot make the loader import anything else).
"""

from __future__ import annotations

import dataclasses
import importlib
import json
import math
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

FORMAT = "drillstem-result"
VERSION = 1

T = TypeVar("T", bound="Saved")

_TAGS = (
    "__dataclass__",
    "__ndarray__",
    "__scalar__",
    "__tuple__",
    "__float__",
    "__complex__",
    "__items__",
)


def _type_name(cls: type) -> str:
    return f"{cls.__module__}:{cls.__qualname__}"


def encode(value: Any, where: str = "result") -> Any:
    """A JSON-ready tree of ``value`` (see the module); TypeError naming ``where`` for a value
    that has no encoding."""
    if value is None or isinstance(value, bool | str):
        return value
    if isinstance(value, np.generic) and value.dtype.kind in "biufc":  # a numpy scalar
        return {"__scalar__": encode(value.item(), where), "dtype": value.dtype.str}
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        number = float(value)
        return number if math.isfinite(number) else {"__float__": repr(number)}
    if isinstance(value, complex):
        return {"__complex__": [encode(value.real), encode(value.imag)]}
    if isinstance(value, np.ndarray):
        if value.dtype.kind == "c":
            data = {"real": encode(value.real, where), "imag": encode(value.imag, where)}
            return {"__ndarray__": data, "dtype": value.dtype.str, "shape": list(value.shape)}
        if value.dtype.kind not in "biufUO":
            raise TypeError(f"{where}: an array of dtype {value.dtype} cannot be saved")
        items = value.ravel().tolist() if value.dtype.kind != "O" else list(value.ravel())
        flat = [encode(v, f"{where}[{i}]") for i, v in enumerate(items)]
        dtype = value.dtype.str if value.dtype.kind != "O" else "object"
        return {"__ndarray__": flat, "dtype": dtype, "shape": list(value.shape)}
    if isinstance(value, list):
        return [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, tuple):
        return {"__tuple__": [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]}
    if isinstance(value, dict):
        if all(isinstance(k, str) and k not in _TAGS for k in value):
            return {k: encode(v, f"{where}.{k}") for k, v in value.items()}
        pairs = [[encode(k, where), encode(v, f"{where}[{k!r}]")] for k, v in value.items()]
        return {"__items__": pairs}
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _encode_dataclass(value, where)
    raise TypeError(f"{where}: a {type(value).__name__} cannot be saved")


def _encode_dataclass(value: Any, where: str) -> dict:
    cls = type(value)
    if not cls.__module__.startswith("drillstem."):
        raise TypeError(f"{where}: a {cls.__name__} is not a drillstem result part")
    names = {f.name for f in dataclasses.fields(value)}
    fields = {
        f.name: encode(getattr(value, f.name), f"{where}.{f.name}")
        for f in dataclasses.fields(value)
        if not f.name.startswith("_") and f.metadata.get("saved", True)
    }
    out = {"__dataclass__": _type_name(cls), "fields": fields}
    extra = {
        k: v
        for k, v in getattr(value, "__dict__", {}).items()
        if k not in names and not k.startswith("_")
    }
    if extra:  # values computed on first use and kept (cached properties)
        out["cached"] = {k: encode(v, f"{where}.{k}") for k, v in extra.items()}
    return out


def _resolve(name: str) -> type:
    module, _, qualname = name.partition(":")
    if not (module == "drillstem" or module.startswith("drillstem.")) or not qualname:
        raise ValueError(f"type {name!r}: not a drillstem result type")
    obj: Any = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part, None)
    if not (isinstance(obj, type) and dataclasses.is_dataclass(obj)):
        raise ValueError(f"type {name!r}: not a drillstem result type")
    return obj


def decode(tree: Any) -> Any:
    """The value ``encode`` gave ``tree`` for."""
    if isinstance(tree, list):
        return [decode(v) for v in tree]
    if not isinstance(tree, dict):
        return tree
    if "__float__" in tree:
        return float(tree["__float__"])
    if "__complex__" in tree:
        real, imag = (decode(v) for v in tree["__complex__"])
        return complex(real, imag)
    if "__tuple__" in tree:
        return tuple(decode(v) for v in tree["__tuple__"])
    if "__items__" in tree:
        return {_hashable(decode(k)): decode(v) for k, v in tree["__items__"]}
    if "__scalar__" in tree:
        return np.dtype(tree["dtype"]).type(decode(tree["__scalar__"]))
    if "__ndarray__" in tree:
        return _decode_array(tree)
    if "__dataclass__" in tree:
        return _decode_dataclass(tree)
    return {k: decode(v) for k, v in tree.items()}


def _hashable(key: Any) -> Any:
    return tuple(_hashable(k) for k in key) if isinstance(key, list | tuple) else key


def _decode_array(tree: dict) -> np.ndarray:
    shape = tuple(tree["shape"])
    data = tree["__ndarray__"]
    if isinstance(data, dict):  # complex: real and imaginary parts
        array = np.empty(shape, dtype=np.dtype(tree["dtype"]))
        array.real, array.imag = decode(data["real"]), decode(data["imag"])  # keeps −0.0
        return array
    items = [decode(v) for v in data]
    if tree["dtype"] == "object":
        array = np.empty(len(items), dtype=object)
        array[:] = items
        return array.reshape(shape)
    return np.array(items, dtype=np.dtype(tree["dtype"])).reshape(shape)


def _decode_dataclass(tree: dict) -> Any:
    cls = _resolve(tree["__dataclass__"])
    values = {k: decode(v) for k, v in tree["fields"].items()}
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - set(fields))
    if unknown:
        raise ValueError(
            f"{cls.__name__}: no field {', '.join(unknown)} (saved by another version?)"
        )
    init = {k: v for k, v in values.items() if fields[k].init}
    obj = cls(**init)
    for name, value in values.items():
        if not fields[name].init:
            object.__setattr__(obj, name, value)
    for name, value in tree.get("cached", {}).items():
        obj.__dict__[name] = decode(value)
    return obj


class Saved:
    """``to_json()`` / ``from_json()`` for a result dataclass (see the module)."""

    def to_json(self, path: str | Path | None = None, *, indent: int | None = None) -> str:
        """The result as JSON text (SI, every field); written atomically to ``path`` if
        given."""
        if hasattr(self, "to_dict"):
            self.to_dict()  # values computed on first use: computed now, so they are saved
        record = {
            "format": FORMAT,
            "version": VERSION,
            "type": _type_name(type(self)),
            "result": encode(self),
        }
        text = json.dumps(record, indent=indent, allow_nan=False)
        if path is not None:
            from ._atomic import write_text_atomically

            write_text_atomically(path, text + "\n")
        return text

    @classmethod
    def from_json(cls: type[T], source: str | Path) -> T:
        """A result from the text :meth:`to_json` gave, or from the file it wrote (a
        ``Path``, or a text that is no JSON object). ``ValueError`` for anything else: another
        format or version, a type other than this class, a field the class does not have."""
        text = source
        if isinstance(source, Path) or not str(source).lstrip().startswith("{"):
            text = Path(source).read_text(encoding="utf-8")
        try:
            record = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not a saved drillstem result: {exc}") from None
        if not isinstance(record, dict) or record.get("format") != FORMAT:
            raise ValueError("not a saved drillstem result (no 'format: drillstem-result')")
        if record.get("version") != VERSION:
            raise ValueError(f"saved result version {record.get('version')!r}: expected {VERSION}")
        result = decode(record["result"])
        if not isinstance(result, cls):
            raise ValueError(f"the file holds a {type(result).__name__}, not a {cls.__name__}")
        return result
