"""README's examples: the "Where the paper lives" table names real files and real functions, so it stays a
true map; the "Use it from Python" block runs and prints what README says it prints."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def paper_table() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Where the paper lives", 1)[1].split("\n## ", 1)[0]
    return [line for line in section.splitlines() if line.startswith("| ") and not line.startswith("| the paper")
            and not line.startswith("| ---")]


def test_every_file_and_name_in_the_paper_table_exists():
    rows = paper_table()
    assert len(rows) >= 15
    checked = 0
    for row in rows:
        where = row.split(" | ", 1)[1]
        # "`agent/operators.py` — `insert_step`, `append_step`; ..." : each file, then the names after its dash
        for part in re.split(r";|, validated|, with its|, applied|, stored|, raised|, said", where):
            files = re.findall(r"`([\w/]+\.(?:py|lark|yaml))`", part)
            if not files:
                continue
            path = ROOT / files[0]
            assert path.exists(), f"{files[0]} (in: {row})"
            after = part.split("—", 1)[1] if "—" in part else ""
            source = path.read_text(encoding="utf-8") if path.is_file() else ""
            for name in re.findall(r"`([A-Za-z_][\w.]*)`", after):
                if name.endswith(".py") or "." in name and name.split(".")[0] in ("generator", "reference", "run"):
                    continue
                leaf = name.split(".")[-1]
                assert re.search(rf"^\s*(def|class) {re.escape(leaf)}\b", source, re.M), f"{name} in {files[0]}"
                checked += 1
    assert checked >= 25


def section(title: str) -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return text.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_the_python_example_runs_and_prints_what_readme_says(tmp_path):
    part = section("Use it from Python")
    code = re.search(r"```python\n(.*?)```", part, re.S).group(1)
    printed = re.search(r"It prints:\n\n```text\n(.*?)```", part, re.S).group(1)
    assert "from minidiarc.app import" in code
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    assert run.stdout == printed, run.stdout


def test_every_name_the_python_example_imports_is_the_package_roots():
    import minidiarc.app
    code = re.search(r"```python\n(.*?)```", section("Use it from Python"), re.S).group(1)
    names = re.search(r"from minidiarc\.app import \(?([^)]*?)\)?\n\n", code, re.S).group(1)
    for name in re.findall(r"\w+", names):
        assert name in minidiarc.app.__all__, name
    assert set(minidiarc.app.__all__) <= set(dir(minidiarc.app))

