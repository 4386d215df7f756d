"""Argument checks and the configuration hand-over shared by every gaitscope call."""

import json
import os
from numbers import Integral, Real

from . import _core


def _describe(value):
    return f"{value!r} (a {type(value).__name__})"


def config_input(config, overrides):
    """The C++ side's ConfigInput for ``config`` (None, a path or a dict) and ``overrides``
    (None or a dict of dotted keys to values, as ``--set`` takes them)."""
    sets = []
    if overrides is not None:
        if not isinstance(overrides, dict):
            raise TypeError(f"overrides: expected a dict of dotted keys to values such as "
                            f"{{'lean.c1': -20}}, got {_describe(overrides)}")
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise TypeError(f"overrides: keys are dotted configuration keys (str), got "
                                f"{_describe(key)}")
            if isinstance(value, bool) or not isinstance(value, (Real, str, type(None), dict)):
                raise TypeError(f"overrides[{key!r}]: expected a number, a word (str), None or a "
                                f"dict for a group, got {_describe(value)}")
            if isinstance(value, Integral):
                value = int(value)
            elif isinstance(value, Real):
                value = float(value)
            text = value if isinstance(value, str) else json.dumps(value)
            sets.append(f"{key}={text}")
    if config is None:
        return _core.ConfigInput(None, None, "", sets)
    if isinstance(config, (str, os.PathLike)):
        return _core.ConfigInput(os.fspath(config), None, "", sets)
    if isinstance(config, dict):
        try:
            text = json.dumps(config, allow_nan=False)
        except (TypeError, ValueError) as error:
            raise TypeError(f"config: the dict is not a JSON document: {error}") from None
        return _core.ConfigInput(None, text, "(dict)", sets)
    raise TypeError(f"config: expected None (the defaults), a path to a JSON configuration or "
                    f"a dict, got {_describe(config)}")


def check_reference(reference):
    if reference is None:
        return ""
    if not isinstance(reference, str) or not reference:
        raise TypeError(f"reference: expected a normative class name (very_slow, slow, free, "
                        f"fast, very_fast) or None (the class nearest the walk's speed), got "
                        f"{_describe(reference)}")
    return reference


def check_number(name, value, allow_none=True, minimum=None):
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{name}: expected a number, got {_describe(value)}")
    value = float(value)
    if minimum is not None and not (value >= minimum):
        raise ValueError(f"{name}: {value!r}: allowed: a number ≥ {minimum}")
    return value


def check_int(name, value, minimum, maximum=None, allow_none=True):
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise TypeError(f"{name}: expected an integer, got {_describe(value)}")
    value = int(value)
    if value < minimum or (maximum is not None and value > maximum):
        allowed = f"from {minimum} to {maximum}" if maximum is not None else f"≥ {minimum}"
        raise ValueError(f"{name}: {value}: allowed: an integer {allowed}")
    return value
