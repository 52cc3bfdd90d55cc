"""The user guide matches the plugin: every help link lands on a section that documents the algorithm."""

import re
from pathlib import Path

from qgis.core import QgsApplication

ROOT = Path(__file__).resolve().parents[2]
GUIDE = ROOT / "docs" / "algorithms.md"
CHANGELOG = ROOT / "CHANGELOG.md"


def _sections(text):
    """anchor → section text (up to the next ``## ``)."""
    parts = re.split(r"^## ", text, flags=re.M)
    out = {}
    for part in parts[1:]:
        m = re.match(r'<a id="([^"]+)"></a>', part)
        if m:
            out[m.group(1)] = part
    return out


def test_every_help_url_anchor_documents_its_algorithm(provider):
    from terrain_mobility.algorithms import ALGORITHMS
    from terrain_mobility.algorithms.base import DOCS_URL

    sections = _sections(GUIDE.read_text(encoding="utf-8"))
    ids = {cls.ALG_ID for cls in ALGORITHMS}
    for alg in QgsApplication.processingRegistry().providerById("terrainmobility").algorithms():
        if alg.name() not in ids:
            continue
        url = alg.helpUrl()
        assert url.startswith(DOCS_URL + "#"), url
        anchor = url.split("#", 1)[1]
        assert anchor in sections, f"docs/algorithms.md has no section #{anchor}: run make docs"
        section = sections[anchor]
        machine = {"PRESET", "MACHINE_FILE", "TARE_MASS_KG"}
        for p in alg.parameterDefinitions():
            if p.isDestination() or p.name() in machine:
                continue
            assert f"`{p.name()}`" in section or f"`{p.name()}`" in sections["machine-parameters"], \
                f"{alg.name()}: parameter {p.name()} undocumented: run make docs"
        for o in alg.outputDefinitions():
            assert f"`{o.name()}`" in section, f"{alg.name()}: output {o.name()} undocumented: run make docs"


def test_reason_legend_lists_every_code():
    from terrain_mobility.model import reasons

    legend = _sections(GUIDE.read_text(encoding="utf-8"))["reason-codes"]
    for code, label in reasons.REASON_LABELS.items():
        assert f"| {code} | {label} |" in legend, label


def test_pictures_exist_and_are_small():
    text = GUIDE.read_text(encoding="utf-8")
    pictures = re.findall(r"(?:\]\(|src=\")(img/[^)\"]+\.png)", text)
    for needed in ("dialog_costsurface", "dialog_optimalroute", "dialog_costsurface_fi"):
        assert f"img/{needed}.png" in pictures, needed
    for rel in pictures:
        path = GUIDE.parent / rel
        assert path.exists(), rel
        if path.name.startswith("dialog_"):  # the screenshots (make screenshots)
            assert path.stat().st_size < 200 * 1024, rel


def test_changelog_is_keep_a_changelog_with_the_metadata_version():
    text = CHANGELOG.read_text(encoding="utf-8")
    assert "Keep a Changelog" in text and "## [Unreleased]" in text
    version = re.search(r"^version=(.+)$", (ROOT / "metadata.txt").read_text(encoding="utf-8"), re.M).group(1)
    assert re.search(rf"^## \[{re.escape(version.strip())}\] - \d{{4}}-\d{{2}}-\d{{2}}$", text, re.M)
    assert re.search(r"^### (Added|Changed|Fixed|Removed|Deprecated|Security)$", text, re.M)
