"""Processing algorithms of the provider.  Append new algorithm classes to ALGORITHMS."""

from .costsurface import CostSurfaceAlgorithm
from .machinereport import MachineReportAlgorithm

ALGORITHMS = [
    MachineReportAlgorithm,
    CostSurfaceAlgorithm,
]
