#!/usr/bin/env python3
"""Translation tooling: extract ``tr()`` strings into the .ts file, check it, compile the .qm.

The plugin translates in ONE Qt context, ``TerrainMobility`` (see ``i18n_support.tr``).
``pylupdate5`` would give every class its own context, so the strings are extracted here with
the :mod:`ast` module instead:

* the literal first argument of every call ``tr("...")``, ``self.tr("...")``, ``x.tr("...")``,
  ``tr_noop("...")`` (a label in a table, translated later by ``tr(label)``) and
  ``QCoreApplication.translate("TerrainMobility", "...")`` (implicitly concatenated literals are
  one string, as Python joins them);
* the labels of module-level tables translated in a loop — ``for _n, label, unit in TABLE:
  tr(label)``, ``for k, (label, *_) in TABLE.items()``, ``tr(TABLE[key][0])`` — read from the
  table's literal rows;
* string literals assigned to the names in :data:`TRANSLATABLE_NAMES` (an algorithm's
  ``TAGS``, the reason labels of ``model/reasons.py``), which the plugin passes through
  ``tr()`` at run time (``model/`` itself must not import Qt).

Usage (from the repository root, with any Python 3 — only the standard library is used)::

    python3 scripts/i18n.py extract        # merge into i18n/terrain_mobility_fi.ts
    python3 scripts/i18n.py check          # fail if a string is missing/untranslated/broken
    python3 scripts/i18n.py release        # lrelease → i18n/terrain_mobility_fi.qm
    python3 scripts/i18n.py untranslated   # JSON {source: ""} of strings still to translate
    python3 scripts/i18n.py apply FILE     # fill translations from JSON {source: translation}

``extract`` keeps every existing translation; a string no longer in the sources keeps its
translation marked ``type="obsolete"`` (``lrelease`` leaves it out), and comes back to life
if the string reappears.
"""

from __future__ import annotations

import argparse
import ast
import json
import os
import re
import shutil
import subprocess
import sys
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Tuple
from xml.etree import ElementTree
from xml.sax.saxutils import escape

ROOT = Path(__file__).resolve().parents[1]
I18N_DIR = ROOT / "i18n"
CONTEXT = "TerrainMobility"
LANGUAGES = {"fi": "fi_FI"}
TRANSLATABLE_NAMES = {"TAGS", "REASON_LABELS"}
# Folders of the repository that are not part of the installed plugin.
EXCLUDED_DIRS = {".git", ".venv", "build", "dist", "bench", "demo_output", "tests", "scripts", "docs",
                 "__pycache__", ".pytest_cache", ".ruff_cache", ".hypothesis", ".qgis-settings", ".ci", "i18n"}

PLACEHOLDER = re.compile(r"\{[^{}]*\}")
TAG = re.compile(r"</?([A-Za-z][A-Za-z0-9]*)\b[^>]*>")


@dataclass
class Message:
    source: str
    translation: str = ""
    status: str = "unfinished"  # "", "unfinished" or "obsolete"
    locations: List[Tuple[str, int]] = field(default_factory=list)


# --- extraction ---------------------------------------------------------------------------
def source_files(root: Path = ROOT) -> List[Path]:
    """Every .py file of the plugin package (no tests, scripts, build or venv)."""
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d not in EXCLUDED_DIRS and not d.startswith("."))
        for name in sorted(filenames):
            if name.endswith(".py"):
                out.append(Path(dirpath) / name)
    return out


def _literal(node) -> Optional[str]:
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    return None


def _is_tr_call(node: ast.Call) -> Optional[ast.AST]:
    """The node of the translatable text argument, if ``node`` is a tr-like call."""
    func = node.func
    name = func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else None
    if name in ("tr", "tr_noop", "QT_TR_NOOP") and node.args:
        return node.args[0]
    if name == "translate" and len(node.args) >= 2 and _literal(node.args[0]) == CONTEXT:
        return node.args[1]
    return None


# --- tables of labels: tr(label) in ``for ..., label, ... in TABLE`` -----------------------------
def _module_tables(tree) -> Dict[str, ast.AST]:
    """Module-level ``NAME = (...)/[...]/{...}`` literals, by name."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and isinstance(node.value, (ast.Tuple, ast.List, ast.Dict)):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    out[t.id] = node.value
    return out


def _path_in_target(target, name: str) -> Optional[List[int]]:
    """Index path of ``name`` inside a for-loop target (``a, (b, *_), c``); None if absent."""
    if isinstance(target, ast.Name):
        return [] if target.id == name else None
    if isinstance(target, (ast.Tuple, ast.List)):
        for i, elt in enumerate(target.elts):
            if isinstance(elt, ast.Starred):
                return None  # positions after a star are unknown
            sub = _path_in_target(elt, name)
            if sub is not None:
                return [i] + sub
    return None


def _rows(iter_node, tables) -> Optional[List[ast.AST]]:
    """The literal rows a for loop iterates: TABLE, TABLE.items() as (key, value), TABLE.values()."""
    if isinstance(iter_node, ast.Name) and iter_node.id in tables:
        value = tables[iter_node.id]
        return list(value.keys) if isinstance(value, ast.Dict) else list(value.elts)
    if (isinstance(iter_node, ast.Call) and isinstance(iter_node.func, ast.Attribute)
            and isinstance(iter_node.func.value, ast.Name) and iter_node.func.value.id in tables):
        value = tables[iter_node.func.value.id]
        if not isinstance(value, ast.Dict):
            return None
        if iter_node.func.attr == "items":
            return [ast.Tuple(elts=[k, v]) for k, v in zip(value.keys, value.values)]
        if iter_node.func.attr == "values":
            return list(value.values)
    return None


def _follow(node, path: List[int]) -> Optional[str]:
    for i in path:
        if not isinstance(node, (ast.Tuple, ast.List)) or i >= len(node.elts):
            return None
        node = node.elts[i]
    return _literal(node)


def _table_strings(arg, loops, tables) -> Optional[List[Tuple[str, int]]]:
    """Strings a non-literal tr() argument takes from a module-level table, or None."""
    if isinstance(arg, ast.Name):
        for loop in reversed(loops):  # innermost loop binding the name
            path = _path_in_target(loop.target, arg.id)
            if path is None:
                continue
            rows = _rows(loop.iter, tables)
            if rows is None:
                return None
            texts = [(_follow(row, path), getattr(row, "lineno", loop.lineno)) for row in rows]
            return [(t, n) for t, n in texts if t]
        return None
    # TABLE[key][0]…: every row of TABLE, then the constant indices
    indices: List[int] = []
    node = arg
    while isinstance(node, ast.Subscript):
        key = node.slice.value if isinstance(node.slice, ast.Index) else node.slice  # py3.8 compatibility
        if isinstance(node.value, ast.Name):
            break
        if not (isinstance(key, ast.Constant) and isinstance(key.value, int)):
            return None
        indices.insert(0, key.value)
        node = node.value
    if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name) and node.value.id in tables:
        value = tables[node.value.id]
        rows = value.values if isinstance(value, ast.Dict) else value.elts
        texts = [(_follow(row, indices), getattr(row, "lineno", 0)) for row in rows]
        return [(t, n) for t, n in texts if t]
    return None


def extract_file(path: Path) -> Tuple[List[Tuple[str, int]], List[Tuple[int, str]]]:
    """(strings with line numbers, warnings about non-literal tr() arguments) of one file."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    tables = _module_tables(tree)
    found: List[Tuple[str, int]] = []
    warnings: List[Tuple[int, str]] = []

    def visit(node, loops, function):
        if isinstance(node, (ast.For, ast.comprehension)):
            loops = loops + [node]
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            function = node.name
        if isinstance(node, ast.Call):
            arg = _is_tr_call(node)
            if arg is not None:
                text = _literal(arg)
                if text is not None:
                    found.append((text, node.lineno))
                else:
                    from_table = _table_strings(arg, loops, tables)
                    if from_table:
                        found.extend(from_table)
                    elif function != "tr":  # the tr() wrappers themselves pass their argument on
                        warnings.append((node.lineno, ast.unparse(arg) if hasattr(ast, "unparse") else "?"))
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(isinstance(t, ast.Name) and t.id in TRANSLATABLE_NAMES for t in targets):
                value = node.value
                items = []
                if isinstance(value, ast.Dict):
                    items = value.values
                elif isinstance(value, (ast.List, ast.Tuple)):
                    items = value.elts
                elif value is not None:
                    items = [value]
                for item in items:
                    text = _literal(item)
                    if text:
                        found.append((text, item.lineno))
        for child in ast.iter_child_nodes(node):
            visit(child, loops, function)

    visit(tree, [], "")
    found.sort(key=lambda t: t[1])
    return found, warnings


def extract(root: Path = ROOT) -> Tuple[OrderedDict[str, List[Tuple[str, int]]], List[str]]:
    """All translatable strings in first-seen order → their locations; and warnings."""
    strings: OrderedDict[str, List[Tuple[str, int]]] = OrderedDict()
    warnings = []
    for path in source_files(root):
        rel = path.relative_to(root).as_posix()
        found, warns = extract_file(path)
        for text, line in found:
            strings.setdefault(text, []).append((rel, line))
        warnings += [f"{rel}:{line}: tr() of a non-literal ({expr}); its values must be extracted "
                     f"another way (TRANSLATABLE_NAMES)" for line, expr in warns]
    return strings, warnings


# --- .ts reading and writing ------------------------------------------------------------------
def ts_path(lang: str) -> Path:
    return I18N_DIR / f"terrain_mobility_{lang}.ts"


def qm_path(lang: str) -> Path:
    return I18N_DIR / f"terrain_mobility_{lang}.qm"


def read_ts(path: Path) -> OrderedDict[str, Message]:
    messages: OrderedDict[str, Message] = OrderedDict()
    if not path.exists():
        return messages
    root = ElementTree.parse(path).getroot()
    for ctx in root.iter("context"):
        if (ctx.findtext("name") or "") != CONTEXT:
            continue
        for msg in ctx.iter("message"):
            source = msg.findtext("source") or ""
            tr_el = msg.find("translation")
            text = (tr_el.text or "") if tr_el is not None else ""
            status = tr_el.get("type", "") if tr_el is not None else "unfinished"
            if status == "vanished":
                status = "obsolete"
            locations = [(loc.get("filename", ""), int(loc.get("line", "0") or 0)) for loc in msg.iter("location")]
            messages[source] = Message(source, text, status, locations)
    return messages


def write_ts(path: Path, lang: str, messages: OrderedDict[str, Message]) -> None:
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        "<!DOCTYPE TS>",
        f'<TS version="2.1" language="{LANGUAGES.get(lang, lang)}" sourcelanguage="en">',
        "<context>",
        f"    <name>{CONTEXT}</name>",
    ]
    for msg in messages.values():
        lines.append("    <message>")
        for filename, line in msg.locations:
            lines.append(f'        <location filename="../{escape(filename)}" line="{line}"/>')
        lines.append(f"        <source>{escape(msg.source)}</source>")
        attr = f' type="{msg.status}"' if msg.status else ""
        lines.append(f"        <translation{attr}>{escape(msg.translation)}</translation>")
        lines.append("    </message>")
    lines += ["</context>", "</TS>", ""]
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".ts.tmp")
    tmp.write_text("\n".join(lines), encoding="utf-8")
    os.replace(tmp, path)


def merge(strings, existing: OrderedDict[str, Message]) -> OrderedDict[str, Message]:
    """Source order first; existing translations kept; vanished strings marked obsolete."""
    merged: OrderedDict[str, Message] = OrderedDict()
    for text, locations in strings.items():
        old = existing.get(text)
        if old is not None and old.translation:
            status = "" if old.status in ("", "obsolete") else old.status
            merged[text] = Message(text, old.translation, status, [(f, n) for f, n in locations])
        else:
            merged[text] = Message(text, "", "unfinished", list(locations))
    for text, old in existing.items():
        if text not in merged and old.translation:
            merged[text] = Message(text, old.translation, "obsolete", [])
    return merged


# --- checks -------------------------------------------------------------------------------------
def tag_names(text: str) -> List[str]:
    return sorted(m.group(0).split()[0].rstrip(">").lower() for m in TAG.finditer(text))


def problems(strings, messages: OrderedDict[str, Message], allow_unfinished: bool = False) -> List[str]:
    out = []
    for text, locations in strings.items():
        where = f"{locations[0][0]}:{locations[0][1]}"
        msg = messages.get(text)
        if msg is None or msg.status == "obsolete":
            out.append(f"missing from the .ts file ({where}): {text[:80]!r}")
            continue
        if not msg.translation or msg.status == "unfinished":
            if not allow_unfinished:
                out.append(f"not translated ({where}): {text[:80]!r}")
            continue
        if sorted(PLACEHOLDER.findall(text)) != sorted(PLACEHOLDER.findall(msg.translation)):
            out.append(f"placeholders differ ({where}): {PLACEHOLDER.findall(text)} vs "
                       f"{PLACEHOLDER.findall(msg.translation)} in {text[:60]!r}")
        if tag_names(text) != tag_names(msg.translation):
            out.append(f"HTML tags differ ({where}): {text[:60]!r}")
    return out


# --- lrelease -------------------------------------------------------------------------------------
def find_lrelease() -> str:
    for candidate in (shutil.which("lrelease"), "/usr/lib/qt5/bin/lrelease", shutil.which("lrelease-qt5")):
        if candidate and os.path.exists(candidate):
            return candidate
    raise SystemExit("lrelease not found: install Debian's qttools5-dev-tools (scripts/setup.sh does)")


def release(lang: str) -> Path:
    out = qm_path(lang)
    subprocess.run([find_lrelease(), "-silent", "-nounfinished", str(ts_path(lang)), "-qm", str(out)], check=True)
    return out


# --- command line -------------------------------------------------------------------------------------
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=["extract", "check", "release", "untranslated", "apply"])
    ap.add_argument("file", nargs="?", help="JSON file for apply")
    ap.add_argument("--lang", default="fi")
    ap.add_argument("--allow-unfinished", action="store_true", help="check: only missing strings fail")
    args = ap.parse_args(argv)
    path = ts_path(args.lang)
    strings, warnings = extract()
    existing = read_ts(path)

    if args.command == "extract":
        merged = merge(strings, existing)
        write_ts(path, args.lang, merged)
        todo = sum(1 for m in merged.values() if m.status == "unfinished")
        obsolete = sum(1 for m in merged.values() if m.status == "obsolete")
        print(f"{path.relative_to(ROOT)}: {len(strings)} strings, {todo} untranslated, {obsolete} obsolete")
        for w in warnings:
            print("note:", w)
        return 0
    if args.command == "check":
        found = problems(strings, existing, args.allow_unfinished)
        for p in found:
            print(p)
        if found:
            print(f"{len(found)} problem(s); run: python3 scripts/i18n.py extract, translate, release")
            return 1
        print(f"{path.relative_to(ROOT)}: all {len(strings)} strings present and translated")
        return 0
    if args.command == "release":
        print(release(args.lang).relative_to(ROOT))
        return 0
    if args.command == "untranslated":
        merged = merge(strings, existing)
        todo = {m.source: "" for m in merged.values() if m.status == "unfinished"}
        json.dump(todo, sys.stdout, ensure_ascii=False, indent=1)
        print()
        return 0
    if args.command == "apply":
        if not args.file:
            ap.error("apply needs a JSON file {source: translation}")
        with open(args.file, encoding="utf-8") as fh:
            given: Dict[str, str] = json.load(fh)
        merged = merge(strings, existing)
        applied = 0
        for source, text in given.items():
            if text and source in merged:
                merged[source].translation = text
                merged[source].status = ""
                applied += 1
        write_ts(path, args.lang, merged)
        unknown = [s for s in given if s not in merged]
        print(f"applied {applied} translations; {len(unknown)} unknown sources")
        for s in unknown:
            print("unknown:", s[:80])
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main())
