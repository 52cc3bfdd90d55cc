#!/usr/bin/env python3
"""Write the user guide docs/algorithms.md from the algorithms themselves.

    make docs      # = .venv/bin/python scripts/algorithm_docs.py

Every algorithm gets a section with the anchor its ``helpUrl`` points to
(``docs/algorithms.md#<alg id>``): its help text, a parameter table (label with units, type,
default, and the paper's equation/table the parameter feeds — :func:`feeds`), its outputs
and its dialog screenshot (docs/img/dialog_<alg id>.png, from ``make screenshots``).  The
shared machine block is documented once; the reason-code legend comes from
model/reasons.py.  The text around it (introduction, worked example) is in this file.
Needs the QGIS Python of the project venv.
"""

from __future__ import annotations

import argparse
import html
import os
import re
import sys
from pathlib import Path

from plugin_import import ensure_package_path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "algorithms.md"
REPO_URL = "https://github.com/terrain-mobility/terrain_mobility/blob/main"

FEEDS_BY_ALGORITHM = {
    ("wetness", "DEM"): "grid; slope, depressions, D8 flow (docs/model.md, Wetness from the DEM)",
    ("wetness", "WATER"): "DTW 0 (water table), like stream cells",
}
"""(algorithm, parameter) → what it feeds, where a shared name means something else there."""

# Parameter → the part of the paper it feeds (shared names mean the same thing everywhere); the
# condition parameters (MOISTURE_PCT, SNOW_DEPTH_RASTER, ICE_BLUE_CM, …) come from model/conditions.py.
FEEDS = {
    "PRESET": "all of §2.1 (machine object)",
    "MACHINE_FILE": "all of §2.1 (machine object)",
    "MACHINE_TYPE": "§2.1.1; load in eq 2.2",
    "TARE_MASS_KG": "eq 2.1–2.3",
    "LOAD_MASS_KG": "eq 2.2–2.3",
    "BOGIE_MASS_KG": "eq 2.2–2.3",
    "WHEELS_PER_AXLE": "n_w in eq 2.1–2.2",
    "WHEELS_REAR": "n_w of eq 2.2",
    "TYRE_WIDTH_M": "b in eq 2.6, 2.8–2.9; B in 3.14, 3.19",
    "TYRE_DIAMETER_M": "d in eq 2.6–2.10, 3.4; snow limit §3.2.1",
    "INFLATION_PRESSURE_KPA": "p_i in eq 2.5",
    "ENGINE_POWER_KW": "P_net, §2.1.5; eq 2.11",
    "POWER_NORM": "P_net = 0.55 (DIN) / 0.50 (SAE) × rated, §2.1.5",
    "WIDTH_M": "clearance no-go, §2.1.3",
    "HEIGHT_M": "clearance no-go, §2.1.3",
    "LENGTH_M": "§2.1.3",
    "GROUND_CLEARANCE_M": "obstacle no-go, §3.1.2",
    "MAX_SPEED_M_S": "v = min(v_max, P_net / F), §7",
    "DEM": "grid; slope (table 3.1) and surface distance of a move",
    "REPROJECT_DEM": "—",
    "SOIL": "soil class → tables 3.2–3.6, 6.1",
    "SOIL_VECTOR": "soil class → tables 3.2–3.6, 6.1",
    "SOIL_FIELD": "soil class → tables 3.2–3.6, 6.1",
    "SOIL_TABLE": "c, φ, γ, E, moisture, k: tables 3.2–3.6, 6.1",
    "SOIL_CODE": "soil class → tables 3.2–3.6",
    "SOIL_CODE_LIST": "Metsäkeskus soiltype → soils.csv row (docs/model.md, Metsäkeskus soil codes)",
    "STREAM_AREA_HA": "stream cells: contributing area ≥ this (Ågren et al. 2014)",
    "DRY_DTW_M": "moisture: natural at DTW ≥ this, liquid limit at DTW 0 (eq 3.21 input)",
    "DRAINAGE_TABLE": "drainagestate → DTW offset and cap (docs/model.md, Drainage state)",
    "SNOW_DENSITY": "eq 3.5 (low) / 3.6 (high)",
    "CHAINS": "snow limit 30 % / 50 % of d, §3.2.1",
    "WATER": "ice instead of soil, §3.2.6",
    "ICE_BLUE_FIELD": "effective ice, table 3.7",
    "ICE_SNOW_FIELD": "effective ice (½ counts), table 3.7",
    "THAW_DAYS_FIELD": "−5 t per day, §3.2.6",
    "AIR_TEMP_FIELD": "+4 °C stop, §3.2.6",
    "DISADVANTAGE": "coefficient of disadvantage, §3.1.3",
    "DISADVANTAGE_FIELD": "coefficient of disadvantage, §3.1.3",
    "HOUR": "time-of-day coefficient, §3.1.3",
    "CLEARANCE": "§2.1.3",
    "CLEARANCE_WIDTH_FIELD": "§2.1.3",
    "CLEARANCE_HEIGHT_FIELD": "§2.1.3",
    "BLOCK_ROWS": "— (memory and speed only)",
    "RESISTANCE": "F_b, §7.1 (b)",
    "REASON": "reason codes (legend below)",
    "START_POINTS": "§7",
    "END_POINTS": "§7",
    "NEIGHBOURS": "move lattice, §7",
    "COST": "energy (kJ) or time (s), §7",
    "LATERAL_LIMIT_DEG": "lateral inclination no-go, §3.1.1",
    "STANDS": "§4",
    "STAND_ID_FIELD": "§4",
    "WEIGHT_FIELD": "§4",
    "VOLUME_RASTER": "haulage centre, §4",
    "CENTRE": "haulage centre, §4",
    "ROADS": "§5",
    "ROAD_FILTER": "§5",
    "GRID": "—",
    "CELL_SIZE": "—",
    "TEMPERATURES": "F (eq 6.1) and P (eq 6.3), §6",
    "DATE_FIELD": "§6",
    "TEMP_FIELD": "F (eq 6.1) and P (eq 6.3)",
    "SNOW_FIELD": "a, table 6.2 (eq 6.2)",
    "DATE": "§6",
    "COLD_CONTENT_CH": "F in eq 6.1",
    "COLD_CONTENT_RASTER": "F in eq 6.1",
    "SLOPE_DEG": "μ_G, table 3.1",
    "PARAMETERS": "§7.2",
    "RANGE_PCT": "§7.2",
    "STEPS": "§7.2",
    "VALUES": "§7.2",
}

MACHINE_BLOCK = ("PRESET", "MACHINE_FILE", "MACHINE_TYPE", "TARE_MASS_KG", "LOAD_MASS_KG", "BOGIE_MASS_KG",
                 "WHEELS_PER_AXLE", "TYRE_WIDTH_M", "TYRE_DIAMETER_M", "INFLATION_PRESSURE_KPA", "ENGINE_POWER_KW",
                 "WHEELS_REAR", "WIDTH_M", "HEIGHT_M", "LENGTH_M", "GROUND_CLEARANCE_M", "MAX_SPEED_M_S",
                 "POWER_NORM")

INTRO = """\
# Terrain Mobility — user guide

Terrain Mobility is a QGIS Processing plugin that tells where a wheeled forest machine
(forwarder, harvester) can drive, at what cost, and the least-cost off-road route — for summer
mud, frozen ground, snow and lake ice.  It implements the terramechanics model of the project's
specification: the machine (wheel loads, tyre deflection, contact pressure, engine power; §2),
the terrain (slope, obstacles, snow, soil bearing capacity, rolling resistance, frost, ice; §3),
stands (§4), roads (§5), the weather (frost and thaw from air temperatures; §6) and the cost
surface and route (§7).  The equations and every modelling choice are in
[model.md](model.md); measured speed is in [benchmarks.md](benchmarks.md).

**Install**: *Plugins ▸ Manage and Install Plugins ▸ Install from ZIP* with
`dist/terrain_mobility-<version>.zip` (`make package`), or link the repository into your
profile (`scripts/setup.sh` does).  The algorithms appear in the Processing toolbox under
**Terrain mobility**, in the groups below, and in the graphical modeller; every one also runs
headless: `qgis_process run terrainmobility:<id> -- NAME=value …`.

**Suomeksi**: under a Finnish QGIS locale (*Settings ▸ Options ▸ General ▸ Locale*, or a
Finnish system locale) every name, label, help text and message is in Finnish
(ajokelpoisuus, kantavuus, routa, kuormatraktori …).  `TERRAIN_MOBILITY_LOCALE=fi` forces it.

<img src="img/dialog_costsurface_fi.png" width="550" alt="Kustannuspinta-dialogi suomeksi">
<img src="img/dialog_optimalroute_fi.png" width="550" alt="Optimaalinen maastoreitti -dialogi suomeksi">

| Group | Algorithms |
|---|---|
{groups}

Numbers are SI with the unit in the label: masses kg, forces kN, lengths m (ice cm),
pressures kPa, power kW, angles degrees, temperatures °C, cold content °C·h.  Every raster
input is aligned to the DEM grid; the DEM must be in a projected CRS in metres (in Finland
ETRS-TM35FIN, EPSG:3067).
"""

EXAMPLE = """\
## <a id="worked-example"></a>Worked example: the sample area

The plugin embeds a deterministic 5 km × 4 km boreal sample area in EPSG:3067
(`resources/sample_area.py`): a DEM with till hills (some flanks steeper than the 8.5°
lateral limit), an esker, a bog, a lake, a soil raster (sandy till on the hills, silty till in the
hollows and on the lower slopes, peat, sand, lean clay, mud), forest stands with volumes, a
DIGIROAD-like road network, the lake polygon with ice thicknesses and a winter of daily
temperatures and snow depths.

One command runs the whole job, for summer, frozen winter and spring thaw:

```sh
bash scripts/demo.sh          # or: make demo
```

It writes `demo_output/` — the wetness (depth to water, soil water content), the frost depth, cost
surface (resistance, friction, reasons)
and stands-to-road results per season, `results.gpkg`, and the map picture below — and
prints how many stands reach a road and their mean forwarding distance.  By hand, in the
toolbox, the same chain is:

1. **Wetness from the DEM** (Terrain): `DEM` = dem.tif, `WATER` = the lake, `SOIL` = soil.tif.
   Output `OUTPUT_MOISTURE`, the soil water content (%) from the depth to water.
2. **Frost depth** (Weather): `SOIL` = soil.tif, `TEMPERATURES` = temperatures.csv,
   `DATE` = the day of the harvest.  Output `OUTPUT_FROST_DEPTH` (m).
3. **Cost surface** (Terrain): `DEM` = dem.tif, `SOIL` = soil.tif,
   `MOISTURE_RASTER` = the moisture of step 1,
   `FROST_DEPTH_RASTER` = the frost depth of step 2, `SNOW_DEPTH_M` = that day's snow,
   `WATER` = the lake with `ICE_BLUE_CM` / `ICE_SNOW_CM`, machine preset `jd1110d` (the demo's; a heavier `komatsu875`
   fails bearing on the summer clay, try it).
   Outputs resistance F_b (kN), friction F_b/F_min and the no-go reasons (legend below).
4. **Stands to road** (Workflow): `STANDS` = stands (id `stand_id`, weight `volume_m3`),
   `ROADS` = roads, `DEM`, `RESISTANCE` = the resistance of step 3 (and its reason
   raster), `CENTRE` = volume_weighted with `VOLUME_RASTER` = volume.tif.  Outputs the
   forwarding routes, the stands with forwarding distance / cost / time / reachable and why
   not, and the landings.

The shipped graphical model **Stands to road with season** (Workflow group,
`resources/models/stands_to_road.model3`) chains the four steps.

![Demo map: cost surface, no-go cells, roads, stands and forwarding routes on the sample area](img/demo_map.png)
"""

LEGEND_HEAD = """\
## <a id="reason-codes"></a>No-go reason codes

The reason raster of **Cost surface** (`OUTPUT_REASON`) holds, per cell, the sum of the
reasons that make the cell impassable for the machine (bit flags; `0` = passable).  A cell
with code 6 fails both bearing capacity (2) and snow depth (4).  The layer is styled with
a legend naming each reason; no-go cells are nodata in the resistance and friction rasters.
Limits that depend on the direction of travel — lateral inclination (§3.1.1) and the power
check on a slope (eq 2.11) — are applied move by move by the route algorithms.

| Code | Reason | Rule |
|---:|---|---|
"""


def feeds() -> dict:
    """Parameter name → the part of the paper it feeds: :data:`FEEDS` and the condition spec."""
    from terrain_mobility.model.conditions import feeds_by_parameter

    return {**FEEDS, **feeds_by_parameter()}


def _cell(text) -> str:
    return html.escape(str(text), quote=False).replace("|", "\\|").replace("\n", " ")


def _default(p) -> str:
    value = p.defaultValue()
    if value is None or value == "":
        return ""
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def _type(p) -> str:
    from qgis.core import QgsProcessingParameterDefinition, QgsProcessingParameterEnum

    t = p.type()
    if isinstance(p, QgsProcessingParameterEnum):
        return "enum: " + ", ".join(p.options())
    flags = []
    if p.flags() & QgsProcessingParameterDefinition.FlagOptional:
        flags.append("optional")
    if p.flags() & QgsProcessingParameterDefinition.FlagAdvanced:
        flags.append("advanced")
    return t + (f" ({', '.join(flags)})" if flags else "")


def reason_rows():
    """(code, label, rule) from model/reasons.py, the rule being each constant's comment."""
    from terrain_mobility.model import reasons

    source = (ROOT / "model" / "reasons.py").read_text(encoding="utf-8")
    rules = dict(re.findall(r"^([A-Z_]+) = \d+\s+# (.*)$", source, flags=re.M))
    names = {getattr(reasons, n): n for n in rules if isinstance(getattr(reasons, n, None), int)}
    return [(code, label, rules.get(names.get(code, ""), "")) for code, label in reasons.REASON_LABELS.items()]


def algorithm_section(alg) -> str:
    from terrain_mobility.algorithms.base import DOCS_URL

    assert alg.helpUrl() == f"{DOCS_URL}#{alg.name()}"
    lines = [f'## <a id="{alg.name()}"></a>{alg.displayName()}', ""]
    icon = f"../resources/icons/{alg.name()}.svg"
    lines.append(f'<img src="{icon}" width="32" height="32" alt=""> **{alg.group()}** group · '
                 f"id `terrainmobility:{alg.name()}`")
    lines += ["", alg.shortHelpString().replace(html_machine_help(), "").strip(), ""]
    params = [p for p in alg.parameterDefinitions() if not p.isDestination()]
    machine = [p for p in params if p.name() in MACHINE_BLOCK]
    own = [p for p in params if p.name() not in MACHINE_BLOCK]
    lines += ["**Parameters**", "", "| Name | Label (unit) | Type | Default | Feeds |", "|---|---|---|---|---|"]
    feed = feeds()
    for p in own:
        lines.append(f"| `{p.name()}` | {_cell(p.description())} | {_cell(_type(p))} | {_cell(_default(p))} | "
                     f"{_cell(FEEDS_BY_ALGORITHM.get((alg.name(), p.name()), feed.get(p.name(), '')))} |")
    if machine:
        lines.append("| machine block | see [Machine parameters](#machine-parameters) | | | §2.1 |")
    lines += ["", "**Outputs**", "", "| Name | Meaning | Type |", "|---|---|---|"]
    for o in alg.outputDefinitions():
        lines.append(f"| `{o.name()}` | {_cell(o.description())} | {_cell(o.type())} |")
    shot = ROOT / "docs" / "img" / f"dialog_{alg.name()}.png"
    if shot.exists():
        lines += ["", f"![The {alg.displayName()} dialog](img/{shot.name})"]
    lines += ["", f"Help button: [{alg.helpUrl()}]({alg.helpUrl()})", ""]
    return "\n".join(lines)


def html_machine_help() -> str:
    from terrain_mobility.algorithms.machine_params import machine_help

    return machine_help()


def machine_section(alg) -> str:
    lines = ['## <a id="machine-parameters"></a>Machine parameters (shared block)', "",
             html_machine_help(), "",
             "Every algorithm that needs a machine has these parameters (empty = from the preset or file).", "",
             "| Name | Label (unit) | Type | Feeds |", "|---|---|---|---|"]
    for p in alg.parameterDefinitions():
        if p.name() in MACHINE_BLOCK:
            lines.append(f"| `{p.name()}` | {_cell(p.description())} | {_cell(_type(p))} | "
                         f"{_cell(feeds().get(p.name(), ''))} |")
    return "\n".join(lines) + "\n"


def render() -> str:
    from qgis.core import QgsApplication

    from terrain_mobility.algorithms import ALGORITHMS
    from terrain_mobility.algorithms.base import group_name

    algs = [cls().create() for cls in ALGORITHMS]
    order = ["machine", "terrain", "weather", "routing", "workflow"]
    groups = []
    for gid in order:
        members = [a for a in algs if a.groupId() == gid]
        if members:
            links = ", ".join(f"[{a.displayName()}](#{a.name()})" for a in members)
            groups.append(f"| {group_name(gid)} | {links} |")
    parts = [INTRO.format(groups="\n".join(groups)), EXAMPLE]
    for gid in order:
        for alg in [a for a in algs if a.groupId() == gid]:
            parts.append(algorithm_section(alg))
    parts.append(machine_section(next(a for a in algs if a.name() == "machinereport")))
    legend = [LEGEND_HEAD.rstrip("\n")]
    for code, label, rule in reason_rows():
        legend.append(f"| {code} | {_cell(label)} | {_cell(rule)} |")
    parts.append("\n".join(legend) + "\n")
    parts.append("## Troubleshooting\n\n"
                 "* *“… is in a geographic CRS”*: reproject the DEM (Raster ▸ Projections ▸ Warp) to "
                 "EPSG:3067 or tick *Reproject a geographic DEM*.\n"
                 "* *“Soil code(s) not in the soil table”*: add the codes to a copy of "
                 "`resources/soils.csv` and give it as `SOIL_TABLE`.\n"
                 "* A stand is *not reachable*: the stands layer says why (`reason`); the reason raster "
                 "of the cost surface shows which limit closes the terrain around it.\n"
                 "* Messages name the parameter (`SNOW_DEPTH_M: …`) as `qgis_process` and the modeller "
                 "use it.\n")
    del QgsApplication  # imported to make sure QGIS is initialised by the caller
    return "\n".join(parts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--check", action="store_true", help="exit 1 if the file is not up to date")
    args = ap.parse_args(argv)
    os.environ["TERRAIN_MOBILITY_LOCALE"] = "en"
    ensure_package_path()
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    text = render()
    app.exitQgis()
    if args.check:
        current = args.out.read_text(encoding="utf-8") if args.out.exists() else ""
        if current != text:
            print(f"{args.out} is out of date: run make docs")
            return 1
        return 0
    args.out.write_text(text, encoding="utf-8")
    print(f"{args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}: {len(text)} characters")
    return 0


if __name__ == "__main__":
    sys.exit(main())
