"""Help-text pieces shared by several algorithms (translated, HTML for the Processing help panel)."""

from __future__ import annotations

from ..i18n_support import tr
from ..model import reasons


def reason_legend() -> str:
    """The no-go reason-code legend of model/reasons.py as an HTML block (labels translated)."""
    rows = "".join(
        f"<tr><td align='right'>{code}</td><td>{tr(label)}</td></tr>"
        for code, label in reasons.REASON_LABELS.items()
    )
    return tr(
        "<h3>No-go reason codes</h3><p>Bit flags: a cell that fails several limits holds their sum "
        "(e.g. 6 = bearing capacity 2 + snow 4); 0 is passable.</p>"
    ) + f"<table>{rows}</table>"
