"""Processing algorithms of the provider.  Append new algorithm classes to ALGORITHMS."""

from .costsurface import CostSurfaceAlgorithm
from .frostdepth import FrostDepthAlgorithm
from .icebearing import IceBearingAlgorithm
from .machinereport import MachineReportAlgorithm
from .sensitivity import SensitivityAlgorithm

ALGORITHMS = [
    MachineReportAlgorithm,
    CostSurfaceAlgorithm,
    FrostDepthAlgorithm,
    IceBearingAlgorithm,
    SensitivityAlgorithm,
]
