"""A run or sweep configuration given as a dict or a path, as the CLI's file and --set overrides."""
import math
import os


def toml_value(value, key):
    """`value` in TOML syntax; ValueError naming `key` for a type TOML has no form for."""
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
        escaped = value.replace("\\", "\\\\").replace('"', '\\"')
        return '"' + escaped + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v, key) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v, key)}" for k, v in value.items()) + "}"
    if hasattr(value, "item"):  # numpy scalars
        return toml_value(value.item(), key)
    raise ValueError(f"{key}: a {type(value).__name__} value has no TOML form")


def existing_path(path):
    """os.fspath(path), after raising OSError (FileNotFoundError, PermissionError, ...) as Python
    gives it when the file cannot be opened for reading."""
    path = os.fspath(path)
    with open(path, "rb"):
        pass
    return path


def overrides(config):
    """(path, ["section.key=value", ...]) for `config`: None (the defaults), a TOML file's path,
    or a dict {section: {key: value}} (keys as in docs/config.md; "section.key": value works
    too)."""
    if config is None:
        return "", []
    if isinstance(config, (str, os.PathLike)):
        return existing_path(config), []
    if not isinstance(config, dict):
        raise ValueError(f"config: expected a dict, a path or None, not {type(config).__name__}")
    out = []
    for section, table in config.items():
        if isinstance(table, dict) and "." not in section:
            for key, value in table.items():
                name = f"{section}.{key}"
                out.append(f"{name}={toml_value(value, name)}")
        else:
            out.append(f"{section}={toml_value(table, section)}")
    return "", out
