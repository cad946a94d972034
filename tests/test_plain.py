"""Answers cross from the student's code to the judge as plain data only."""

import json

import numpy as np
import pytest

from lessons.plain import Function, PlainDataError, Raised, Unsupported, from_plain, raised, to_plain


@pytest.mark.parametrize("value", [None, Ellipsis, True, 3, -2.5, float("nan"), float("inf"), "b",
                                   [1, 2.0], (np.ones(3), 0.5), np.arange(6.0).reshape(2, 3),
                                   np.float64(1.25), [[1, 2], [3]]])
def test_values_survive_a_json_round_trip(value):
    back = from_plain(json.loads(json.dumps(to_plain(value))))
    assert repr(to_plain(back)) == repr(to_plain(value))


def test_objects_that_pretend_become_unsupported():
    class Anything:
        def __eq__(self, other):
            return True

    back = from_plain(to_plain(Anything()))
    assert isinstance(back, Unsupported) and back.type_name == "Anything"
    assert isinstance(from_plain(to_plain(len)), Function)
    error = from_plain(raised(IndexError("index 3")))
    assert isinstance(error, Raised) and error.type_name == "IndexError"


@pytest.mark.parametrize("forged", [
    {"t": "array", "shape": [2], "v": [1.0]},               # shape and numbers disagree
    {"t": "array", "shape": [1], "v": ["1e999"]},           # not a number
    {"t": "number", "v": True},
    {"t": "pickle", "v": "gASV"},
    [1, 2, 3],
    {"t": "list", "items": [{"t": "number", "v": "x"}]},
])
def test_forged_records_are_refused(forged):
    with pytest.raises(PlainDataError):
        from_plain(forged)
