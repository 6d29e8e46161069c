"""The round-trip check of a saved result (``to_json`` → ``from_json``), shared by the tests of
each package's results."""

from __future__ import annotations

import dataclasses
import json

import numpy as np


def same(a, b, where: str = "result") -> None:
    """``a`` and ``b`` equal to the last bit, field by field (arrays with their dtype and
    shape, NaN equal to NaN, the sign of a zero kept); fields named ``_…`` or marked
    ``metadata={"saved": False}`` (a solver's working state, not saved) skipped."""
    assert type(a) is type(b), f"{where}: {type(a).__name__} != {type(b).__name__}"
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            if not f.name.startswith("_") and f.metadata.get("saved", True):
                same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, where
        if a.dtype.kind in "fc":
            assert np.array_equal(a, b, equal_nan=True), where
            assert np.array_equal(np.signbit(a.real), np.signbit(b.real)), where
        else:
            for x, y in zip(a.ravel(), b.ravel(), strict=True):
                same(x, y, f"{where}[]")
    elif isinstance(a, list | tuple):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            same(x, y, f"{where}[{i}]")
    elif isinstance(a, dict):
        assert list(a) == list(b), where
        for k in a:
            same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, float | np.floating) and np.isnan(a):
        assert np.isnan(b), where
    elif isinstance(a, float | np.floating) and a == 0:
        assert b == 0 and np.signbit(a) == np.signbit(b), where
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


def assert_round_trip(result, tmp_path=None):
    """Save ``result`` and load it back: every field the same to the last bit, the same
    ``to_dict()`` (what ``--json`` prints) and the same saved text again; through a file too
    when ``tmp_path`` is given. Exact, no tolerance: JSON writes each float's shortest repr,
    which reads back as the same double."""
    text = result.to_json()
    back = type(result).from_json(text)
    same(result, back)
    assert json.loads(json.dumps(back.to_dict(), default=repr)) == json.loads(
        json.dumps(result.to_dict(), default=repr)
    )
    assert json.loads(back.to_json()) == json.loads(text)
    if tmp_path is not None:
        path = tmp_path / f"{type(result).__name__}.json"
        result.to_json(path)
        same(result, type(result).from_json(path))
    return back
