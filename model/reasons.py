"""No-go reason codes of a cost-surface cell (bit flags, combined with ``|``).

A cell is passable when its code is ``GO`` (0).  Several limits can fail at once;
each sets its bit.  The legend of the reason raster uses :data:`REASON_LABELS`.
Per-move limits (lateral inclination, §3.1.1, and the power check on a slope,
eq 2.11) are not cell properties: the route solver applies them move by move.
"""

GO = 0
NODATA = 1            # an input (DEM, soil, a condition raster) has no value here
BEARING_CAPACITY = 2  # wheel load above the safe wheel load, eq 3.10-3.16 / 3.22-3.23
SNOW_DEPTH = 4        # snow deeper than 30 % (no chains) / 50 % (chains) of d, §3.2.1
OBSTACLE = 8          # an obstacle higher than the ground clearance, §3.1.2
POWER = 16            # P_net / F_b < 0.1 m/s already on flat ground, eq 2.11
FORBIDDEN = 32        # coefficient of disadvantage infinite, §3.1.3
ICE = 64              # water whose ice cannot carry the machine, §3.2.6
SINKAGE = 128         # sinkage beyond the wheel geometry (eq 2.7 has no solution), §3.2.3
CLEARANCE = 256       # machine wider or higher than a passage allows, §2.1.3

REASON_LABELS = {
    GO: "passable",
    NODATA: "no data",
    BEARING_CAPACITY: "soil bearing capacity exceeded",
    SNOW_DEPTH: "snow too deep",
    OBSTACLE: "obstacle too high",
    POWER: "engine power insufficient",
    FORBIDDEN: "forbidden area",
    ICE: "ice too weak or open water",
    SINKAGE: "sinkage beyond wheel geometry",
    CLEARANCE: "machine too wide or high for passage",
}


def describe(code: int) -> str:
    """Human-readable list of the reasons set in ``code``."""
    code = int(code)
    if code == GO:
        return REASON_LABELS[GO]
    return ", ".join(label for bit, label in REASON_LABELS.items() if bit and code & bit)
