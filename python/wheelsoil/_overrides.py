"""Overrides given in Python as the command line's --set assignments ("KEY=VALUE").

A dict's values are written as TOML values: a str as given (the command line's rule: a TOML value,
else a bare word that is a string, so "30 in" is a length and "ale" a word), a bool as true/false,
a number with every digit Python keeps (repr), a list or tuple as a TOML array. A list of
"KEY=VALUE" strings is taken as it is.
"""
import json
import math


def toml_value(value, top_level=True):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return value if top_level else json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v, top_level=False) for v in value) + "]"
    raise TypeError(f"an override's value must be a str, bool, number or list, not {type(value).__name__}")


def assignments(overrides):
    if isinstance(overrides, dict):
        out = []
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise TypeError(f"an override's key must be a dotted str such as 'wheel.radius', not {key!r}")
            out.append(f"{key}={toml_value(value)}")
        return out
    if isinstance(overrides, str):
        return [overrides]
    out = list(overrides)
    for item in out:
        if not isinstance(item, str):
            raise TypeError(f"an override must be a 'KEY=VALUE' str, not {item!r}")
    return out
