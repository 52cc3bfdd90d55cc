"""model/timing.py: phase timings for bench/ are exclusive, add up by name and cost nothing when off."""

import json
import time

from terrain_mobility.model import timing


def _busy(seconds):
    t = time.process_time()
    while time.process_time() - t < seconds:
        pass


def test_off_by_default_records_nothing(monkeypatch):
    monkeypatch.setattr(timing, "_PATH", None)
    monkeypatch.setattr(timing, "_ORDER", [])
    with timing.phase("a"):
        _busy(0.001)
    timing.gap("rest")
    assert timing.phases() == []


def test_nested_phases_are_exclusive_and_repeated_ones_add_up(monkeypatch, tmp_path):
    out = tmp_path / "phases.json"
    monkeypatch.setattr(timing, "_PATH", str(out))
    for name in ("_ORDER", "_STACK"):
        monkeypatch.setattr(timing, name, [])
    for name in ("_CPU", "_WALL"):
        monkeypatch.setattr(timing, name, {})
    with timing.phase("outer"):
        _busy(0.02)
        for _ in range(2):
            with timing.phase("inner"):
                _busy(0.03)
    timing.write()
    data = json.loads(out.read_text())
    got = {name: cpu for name, cpu, _wall in data["phases"]}
    assert list(got) == ["outer", "inner"]
    assert 0.06 <= got["inner"] < 0.09      # two inner phases, added
    assert 0.02 <= got["outer"] < 0.05      # without the inner ones
    assert data["cpu_s"] >= got["inner"] + got["outer"]
