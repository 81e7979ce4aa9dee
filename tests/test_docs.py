"""The README and docs/ are for users: the README's Python example runs, every command they show
is a real subcommand with real flags, every repository path they name exists, the README stays
short, and no numbered development round is mentioned in them, the package or the tests."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = [README, *sorted((ROOT / "docs").glob("*.md"))]
README_MAX_BYTES = 12_000

# `nmp-sumo SUB ...` in a code span, not `.venv/bin/nmp-sumo` or `nmp-sumo's`
_CMD = re.compile(r"(?<![\w/.-])nmp-sumo\s+([^;&]*)")
_FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")
_PATH = re.compile(r"(?<![\w/.:-])((?:nmp_sumo|tests|docs|sumo_nets|training|evaluation)/[\w./-]*)")

# the --help of nmp-sumo, of every subcommand and of every benchmark, from cli.main in one process:
# {"": the top level, "drive": ..., "bench sim": ..., "dataset info": ...}
_HELP_SCRIPT = r"""
import contextlib, io, json, re
from nmp_sumo.apps.cli import main

def help_of(argv):
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        try:
            main(argv + ["--help"])
        except SystemExit:
            pass
    return buf.getvalue()

def choices(text):  # the {a,b,c} of an argparse usage line
    m = re.search(r"\{([\w,-]+)\}", text)
    return m.group(1).split(",") if m else []

out = {"": help_of([])}
for sub in choices(out[""]):
    out[sub] = help_of([sub])
for name in choices(out.get("bench", "")):
    out["bench " + name] = help_of(["bench", name])
out["dataset info"] = help_of(["dataset", "info"])
print(json.dumps(out))
"""


def code_spans(text: str) -> list[str]:
    """Each line of a fenced block (backslash continuations joined) and each inline code span,
    with Markdown's table escape ``\\|`` undone."""
    spans: list[str] = []

    def fence(m: re.Match) -> str:
        spans.extend(m.group(1).replace("\\\n", " ").splitlines())
        return ""

    rest = re.sub(r"^```[^\n]*\n(.*?)^```", fence, text, flags=re.S | re.M)
    spans += [s.replace("\n", " ") for s in re.findall(r"`([^`]+)`", rest)]
    return [s.replace("\\|", "|") for s in spans]


def commands(text: str) -> list[tuple[list[str], list[str]]]:
    """``(argv of the subcommand, flags written after it)`` for every ``nmp-sumo`` command in the
    code spans of ``text``; ``bench a|b --json`` gives one entry per benchmark."""
    out = []
    for span in code_spans(text):
        span = span.split(" #")[0]  # a shell comment
        for m in _CMD.finditer(span):
            seg = m.group(1).split("nmp-sumo")[0]
            words = seg.split()
            if not words or words[0].startswith("-"):
                continue
            flags = _FLAG.findall(seg)
            if words[0] == "bench" and len(words) > 1:
                out += [(["bench", name], flags) for name in words[1].split("|")]
            elif words[0] == "dataset" and len(words) > 1:
                out.append((["dataset", words[1]], flags))
            else:
                out.append(([words[0]], flags))
    return out


@lru_cache(maxsize=None)
def helps() -> dict[str, str]:
    r = subprocess.run([sys.executable, "-c", _HELP_SCRIPT], capture_output=True, text=True, cwd=ROOT,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads(r.stdout)


def problems(found: list[tuple[list[str], list[str]]]) -> list[str]:
    """Every command of ``found`` that is not a real subcommand, or has a flag its --help lacks."""
    texts = helps()
    bad = []
    for argv, flags in found:
        if " ".join(argv) not in texts:
            bad.append(f"nmp-sumo {' '.join(argv)}: no such subcommand")
            continue
        text = texts[" ".join(argv)]
        bad += [f"nmp-sumo {' '.join(argv)} {f}: not in its --help" for f in flags
                if not re.search(rf"(?<![\w-]){re.escape(f)}(?![\w-])", text)]
    return bad


def test_every_documented_command_is_in_the_cli_help():
    found = [c for doc in DOCS for c in commands(doc.read_text())]
    subs = {argv[0] for argv, _ in found}
    # the extractor sees the docs' commands (so this test can fail on them)
    assert {"simulate", "generate", "train", "eval", "drive", "bench", "demo", "dataset"} <= subs, subs
    assert sum(len(flags) for _, flags in found) > 100
    assert problems(found) == []


def test_a_made_up_command_or_flag_is_caught():
    text = ("`nmp-sumo drive --planner nmp --no-such-flag` and `nmp-sumo fly --high` and "
            "`nmp-sumo bench sim\\|warp --json`\n```\nnmp-sumo eval --data D \\\n    --bogus 1\n```\n")
    assert sorted(problems(commands(text))) == [
        "nmp-sumo bench warp: no such subcommand",
        "nmp-sumo drive --no-such-flag: not in its --help",
        "nmp-sumo eval --bogus: not in its --help",
        "nmp-sumo fly: no such subcommand",
    ]


def test_every_repository_path_in_the_docs_exists():
    missing = []
    for doc in DOCS:
        for span in code_spans(doc.read_text()):
            missing += [f"{doc.name}: {p}" for p in _PATH.findall(span)
                        if not (ROOT / p.rstrip(".,:;)")).exists()]
    assert missing == []


def test_readme_is_at_most_12_kb():
    assert README.stat().st_size <= README_MAX_BYTES


def test_no_numbered_development_rounds_in_docs_code_or_tests():
    # the phrase is built from pieces so that this file does not contain it
    pattern = re.compile("sess" + r"ion [0-9]", re.I)
    hits = []
    for top in [README, ROOT / "docs", ROOT / "nmp_sumo", ROOT / "tests"]:
        for path in [top] if top.is_file() else sorted(top.rglob("*")):
            if not path.is_file() or "__pycache__" in path.parts:
                continue
            for n, line in enumerate(path.read_bytes().decode("utf-8", "ignore").splitlines(), 1):
                if pattern.search(line):
                    hits.append(f"{path.relative_to(ROOT)}:{n}")
    assert hits == []


def test_readme_python_example_runs(tmp_path):
    blocks = re.findall(r"^```python\n(.*?)^```", README.read_text(), flags=re.S | re.M)
    assert len(blocks) == 1
    r = subprocess.run([sys.executable, "-c", blocks[0]], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r"route completion (\d\.\d{3}), collisions (\d+), DS (\d+\.\d)", r.stdout)
    assert m, r.stdout
    rc, ds = float(m.group(1)), float(m.group(3))
    assert 0.0 < rc < 1.0  # 2 s of a route: the ego moved, and did not arrive
    assert 0.0 <= ds <= 100.0 * rc + 0.05  # the driving score is capped by route completion
    assert list(tmp_path.iterdir()) == []  # the example writes no file
