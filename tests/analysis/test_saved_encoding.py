"""The encoding of saved results (``drillstem._saved``): the values a result holds come back
exactly, and a file cannot make the loader build anything but a drillstem dataclass."""

from __future__ import annotations

import json

import numpy as np
import pytest

from drillstem._saved import decode, encode
from drillstem.analysis.statics import StaticsResult


def round_trip(value):
    return decode(json.loads(json.dumps(encode(value), allow_nan=False)))


def test_values_come_back_exactly():
    value = {
        "floats": [1.0 / 3.0, -0.0, float("nan"), float("inf"), -float("inf"), 5e-324],
        "array": np.array([[1.5, -0.0], [np.nan, 2.0]]),
        "complex": np.array([1 - 2j, complex(-0.0, 3.0)]),
        "ints": np.arange(3, dtype=np.int32),
        "bools": np.array([True, False]),
        "scalars": (np.float64(0.1), np.int64(7), np.bool_(True)),
        "keys": {3: "int", (1, 2): "tuple"},
        "tag-like key": {"__tuple__": 1},
        "none": None,
    }
    back = round_trip(value)
    assert back["floats"][0] == 1.0 / 3.0 and back["floats"][-1] == 5e-324
    assert np.signbit(back["floats"][1]) and np.isnan(back["floats"][2])
    assert back["floats"][3:5] == [float("inf"), -float("inf")]
    for key in ("array", "complex", "ints", "bools"):
        assert back[key].dtype == value[key].dtype and back[key].shape == value[key].shape
        assert np.array_equal(back[key], value[key], equal_nan=key == "array")
    assert np.signbit(back["array"][0, 1]) and np.signbit(back["complex"][1].real)
    assert [type(v) for v in back["scalars"]] == [np.float64, np.int64, np.bool_]
    assert isinstance(back["scalars"], tuple)
    assert back["keys"] == {3: "int", (1, 2): "tuple"}
    assert back["tag-like key"] == {"__tuple__": 1}
    assert back["none"] is None


def test_only_drillstem_dataclasses_load():
    for name in ("os:system", "subprocess:Popen", "drillstem.case.units:to_si"):
        record = {"__dataclass__": name, "fields": {}}
        with pytest.raises(ValueError, match="not a drillstem result type"):
            decode(record)


def test_an_unknown_field_is_refused():
    text = json.dumps(
        {
            "format": "drillstem-result",
            "version": 1,
            "type": "drillstem.analysis.statics:StaticsResult",
            "result": {
                "__dataclass__": "drillstem.analysis.statics:StaticsResult",
                "fields": {"case_name": "x", "colour": "red"},
            },
        }
    )
    with pytest.raises(ValueError, match="no field colour"):
        StaticsResult.from_json(text)


def test_what_has_no_encoding_is_named():
    with pytest.raises(TypeError, match=r"result.solver: a object cannot be saved"):
        encode({"solver": object()})
