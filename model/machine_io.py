"""Machine presets and machine JSON files: reading, validation, writing.

A machine file is a JSON object with the fields of :class:`model.machine.Machine`
(see ``resources/machines.json`` for complete examples).  Partial files are
completed from a base machine (a preset), so a user may store only what differs.
"""

from __future__ import annotations

import json
from dataclasses import fields, replace
from pathlib import Path
from typing import Dict, List, Tuple

from .machine import MACHINE_TYPES, POWER_NORMS, Machine

__all__ = [
    "MachineError",
    "PRESETS_PATH",
    "LIMITS",
    "load_presets",
    "preset_ids",
    "preset_machine",
    "machine_from_dict",
    "read_machine_file",
    "write_machine_file",
    "validate_machine",
]

PRESETS_PATH = Path(__file__).resolve().parents[1] / "resources" / "machines.json"


class MachineError(ValueError):
    """A machine definition the model cannot use; the message names the field and range."""


# Accepted ranges: (min exclusive?, min, max).  Units as the field names say.
LIMITS: Dict[str, Tuple[bool, float, float]] = {
    "tare_mass_kg": (True, 0.0, 200000.0),
    "load_mass_kg": (False, 0.0, 200000.0),
    "bogie_mass_kg": (False, 0.0, 200000.0),
    "wheels_front": (True, 0.0, 16.0),
    "wheels_rear": (True, 0.0, 16.0),
    "tyre_width_front_m": (True, 0.0, 3.0),
    "tyre_width_rear_m": (True, 0.0, 3.0),
    "tyre_diameter_front_m": (True, 0.0, 4.0),
    "tyre_diameter_rear_m": (True, 0.0, 4.0),
    "inflation_pressure_front_kpa": (True, 0.0, 1000.0),
    "inflation_pressure_rear_kpa": (True, 0.0, 1000.0),
    "engine_power_kw": (True, 0.0, 2000.0),
    "height_m": (True, 0.0, 10.0),
    "length_m": (True, 0.0, 40.0),
    "width_m": (True, 0.0, 10.0),
    "ground_clearance_m": (True, 0.0, 3.0),
    "max_speed_m_s": (True, 0.0, 20.0),
}
MAX_TOTAL_MASS_KG = 200000.0

_FIELD_NAMES = [f.name for f in fields(Machine)]


def load_presets(path: Path = PRESETS_PATH) -> Dict[str, Machine]:
    """All presets of ``resources/machines.json`` as Machines, keyed by preset id."""
    with open(path, encoding="utf-8") as fh:
        data = json.load(fh)
    return {key: machine_from_dict(value, base=Machine()) for key, value in data["presets"].items()}


def preset_ids(path: Path = PRESETS_PATH) -> List[str]:
    with open(path, encoding="utf-8") as fh:
        return list(json.load(fh)["presets"].keys())


def preset_machine(preset_id: str, path: Path = PRESETS_PATH) -> Machine:
    presets = load_presets(path)
    if preset_id not in presets:
        raise MachineError(f"Unknown machine preset '{preset_id}'. Known presets: {', '.join(presets)}.")
    return presets[preset_id]


def machine_from_dict(data: dict, base: Machine = None) -> Machine:
    """A Machine from a dict of Machine fields, completing missing ones from ``base``."""
    if not isinstance(data, dict):
        raise MachineError("A machine definition must be a JSON object of machine fields.")
    unknown = sorted(k for k in data if k not in _FIELD_NAMES and not k.startswith("_"))
    if unknown:
        raise MachineError(
            f"Unknown machine field(s): {', '.join(unknown)}. Known fields: {', '.join(_FIELD_NAMES)}."
        )
    values = {k: v for k, v in data.items() if k in _FIELD_NAMES}
    for key, value in values.items():
        if key in ("name", "machine_type", "power_norm", "source"):
            if not isinstance(value, str):
                raise MachineError(f"Machine field '{key}' must be text, got {value!r}.")
        elif isinstance(value, bool) or not isinstance(value, (int, float)):
            raise MachineError(f"Machine field '{key}' must be a number, got {value!r}.")
    machine = replace(base or Machine(), **values)
    validate_machine(machine)
    return machine


def problems(machine: Machine) -> List[str]:
    """Every range violation of a machine, as messages naming the field and the range."""
    out = []
    for name, (exclusive, lo, hi) in LIMITS.items():
        value = getattr(machine, name)
        low_bad = value <= lo if exclusive else value < lo
        if low_bad or value > hi:
            op = ">" if exclusive else "≥"
            out.append(f"{name} = {value:g} is outside the accepted range ({op} {lo:g} and ≤ {hi:g}).")
    for name in ("wheels_front", "wheels_rear"):
        if float(getattr(machine, name)) != int(getattr(machine, name)):
            out.append(f"{name} must be a whole number of wheels, got {getattr(machine, name)}.")
    for axle in ("front", "rear"):
        b = getattr(machine, f"tyre_width_{axle}_m")
        d = getattr(machine, f"tyre_diameter_{axle}_m")
        if b >= d:
            out.append(f"tyre_width_{axle}_m ({b:g} m) must be smaller than tyre_diameter_{axle}_m ({d:g} m).")
    if machine.total_mass_kg > MAX_TOTAL_MASS_KG:
        out.append(f"Total mass {machine.total_mass_kg:g} kg exceeds {MAX_TOTAL_MASS_KG:g} kg (200 t).")
    if machine.machine_type not in MACHINE_TYPES:
        out.append(f"machine_type must be one of {', '.join(MACHINE_TYPES)}, got '{machine.machine_type}'.")
    if machine.power_norm not in POWER_NORMS:
        out.append(f"power_norm must be one of {', '.join(POWER_NORMS)}, got '{machine.power_norm}'.")
    return out


def validate_machine(machine: Machine) -> Machine:
    msgs = problems(machine)
    if msgs:
        raise MachineError(" ".join(msgs))
    return machine


def read_machine_file(path, base: Machine = None) -> Machine:
    """Read a machine JSON file (an object of Machine fields, or ``{"machine": {...}}``)."""
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except OSError as exc:
        raise MachineError(f"Cannot read machine file '{path}': {exc.strerror or exc}.") from exc
    except json.JSONDecodeError as exc:
        raise MachineError(f"Machine file '{path}' is not valid JSON: {exc.msg} at line {exc.lineno}.") from exc
    if isinstance(data, dict) and isinstance(data.get("machine"), dict):
        data = data["machine"]
    try:
        return machine_from_dict(data, base=base)
    except MachineError as exc:
        raise MachineError(f"Machine file '{path}': {exc}") from exc


def write_machine_file(machine: Machine, path, extra: Dict = None) -> None:
    data = {"machine": machine.to_dict()}
    if extra:
        data.update(extra)
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(data, fh, indent=2, ensure_ascii=False)
        fh.write("\n")


