"""Processing algorithms of the provider.  Append new algorithm classes to ALGORITHMS."""

from .machinereport import MachineReportAlgorithm

ALGORITHMS = [
    MachineReportAlgorithm,
]
