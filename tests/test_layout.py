"""The layout of docs/architecture.md holds: the folders at the root, the "may import" table, one name per module."""

import importlib
import pkgutil
import subprocess
import sys
import textwrap
from pathlib import Path

import minidiarc.agent
from layout import FOLDERS, doc_citations, import_cycles, import_violations, twice_loaded, yaml_reads

ROOT = Path(__file__).resolve().parents[1]


def test_the_design_cards_folders_are_at_the_root():
    for folder in [*FOLDERS, "tests", "transcripts"]:
        assert (ROOT / folder).is_dir(), folder
    assert (ROOT / "pyproject.toml").is_file() and (ROOT / "README.md").is_file()
    assert not (ROOT / "minidiarc").exists()


def test_the_package_imports_from_the_root_folders():
    # the tests run against this checkout (an editable install); a plain install is checked by .ci/run
    folder = Path(minidiarc.agent.__file__).resolve().parent
    assert folder == (ROOT / "agent").resolve(), f"the tests import {folder}, not this checkout: pip install -e ."


def test_every_module_keeps_to_the_import_table():
    assert import_violations(ROOT) == []


def _tree(tmp_path, files):
    for rel, text in files.items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
    for folder in FOLDERS:
        (tmp_path / folder).mkdir(exist_ok=True)
    return tmp_path


def test_the_import_table_check_finds_each_kind_of_break(tmp_path):
    root = _tree(tmp_path, {
        "agent/terms.py": "from minidiarc.components.nl import understanding\n",
        "agent/store.py": "from minidiarc.app.cli import main\n",
        "agent/codec.py": "import zenoh\n",
        "components/nl/frames.py": "from minidiarc.components.goals import manager\n",
        "components/nl/lexicon.py": "from minidiarc.components.nl import frames\n",  # its own package: fine
        "components/modifier.py": "from minidiarc.components import actiondb\n",
        "sim/arm.py": "from minidiarc.app import launcher\n",
        "sim/world.py": "import pybullet\n",  # fine
        "components/sequencer.py": "import pybullet_data\n",
        "agent/app/launcher.py": "from minidiarc.components.goals import manager\n",   # the assembly's old home
        "components/actiondb.py": "from minidiarc.app.launcher import Robot\n",
        "sim/body.py": "from minidiarc.components.goals import beliefs\n",
        "app/repl.py": "from agent.terms import parse_term\n",
        "app/cli.py": "from minidiarc.components.nl import understanding\nfrom minidiarc.sim.world import World\n",
    })
    found = "\n".join(import_violations(root))
    assert "agent/terms.py:1: the kernel imports minidiarc.components.nl" in found
    assert "agent/store.py:1: the kernel imports minidiarc.app.cli" in found
    assert "agent/codec.py:1: zenoh may be imported only by minidiarc.agent.bus" in found
    assert "components/nl/frames.py:1: minidiarc.components.nl imports another component" in found
    assert "components/modifier.py:1: minidiarc.components.modifier imports another component" in found
    assert "sim/arm.py:1: the simulator imports minidiarc.app" in found
    assert "components/sequencer.py:1: pybullet_data may be imported only by minidiarc.sim" in found
    assert "agent/app/launcher.py:1: the kernel imports minidiarc.components.goals" in found
    assert "components/actiondb.py:1: a component imports minidiarc.app.launcher" in found
    assert "sim/body.py:1: the simulator imports minidiarc.components.goals" in found
    assert "app/repl.py:1: imports agent.terms by its folder name, not minidiarc.agent.terms" in found
    assert "lexicon.py" not in found and "sim/world.py" not in found and "app/cli.py" not in found   # the top floor
    assert {line.split(":")[0] for line in found.splitlines()} == {
        "agent/terms.py", "agent/store.py", "agent/codec.py", "components/nl/frames.py", "components/modifier.py",
        "sim/arm.py", "components/sequencer.py", "agent/app/launcher.py", "components/actiondb.py", "sim/body.py",
        "app/repl.py"}, found


YAML_PENDING = {"components/nl/lexicon.py"}
"""Files still reading YAML their own way, each until its owner moves it to the one reader (the language
component is being rewritten; its lexicon reads the same data through ``yamlsafe.load``)."""


def test_yaml_is_read_one_way():
    found = yaml_reads(ROOT)
    files = {line.split(":")[0] for line in found}
    assert files - YAML_PENDING == set(), found
    assert YAML_PENDING <= files, f"{YAML_PENDING - files} reads YAML with yamlsafe now: take it off YAML_PENDING"


def test_the_yaml_check_finds_each_reader(tmp_path):
    root = _tree(tmp_path, {
        "agent/yamlsafe.py": "import yaml\nyaml.compose(t, Loader=L)\n",                 # the reader itself
        "app/team.py": "import yaml\ndata = yaml.safe_load(text)\nyaml.safe_dump(data)\n",  # dump: fine
        "sim/config.py": "import yaml\ndef f(t):\n    return yaml.load(t, Loader=yaml.CSafeLoader)\n",
    })
    assert yaml_reads(root) == [
        "app/team.py:2: yaml.safe_load (read YAML with minidiarc.agent.yamlsafe)",
        "sim/config.py:3: yaml.load (read YAML with minidiarc.agent.yamlsafe)",
    ]


CITATION_PENDING = {"grammars/terms.lark:1: cites 'DESIGN.md', outside the repository"}
"""Citations left to their owner (the grammars are being rewritten with the language component)."""


def test_the_code_cites_the_repositorys_own_docs():
    found = doc_citations(ROOT)
    assert set(found) - CITATION_PENDING == set(), found
    assert CITATION_PENDING <= set(found), f"{CITATION_PENDING - set(found)} is fixed: take it off CITATION_PENDING"


def test_the_citation_check_finds_each_kind_of_bad_citation(tmp_path):
    root = _tree(tmp_path, {
        "docs/scripts.md": "# Scripts\n\n## The operators\n",
        "agent/operators.py": '"""By the rules of docs/scripts.md "The operators"."""\n',                 # fine
        "agent/codec.py": '"""The format (docs/scripts.md "The file format")."""\n',
        "agent/bus.py": "# each pitfall in " + "/wo" + "rk/shared/notes/zenoh.md\n",   # a machine's path
        "sim/world.py": '"""See DESIGN.md and docs/sim.md."""\n',
    })
    (root / "pyproject.toml").write_text("")
    assert sorted(doc_citations(root)) == [
        "agent/bus.py:1: cites '" + "/wo" + "rk/', outside the repository",
        'agent/codec.py:1: cites docs/scripts.md "The file format", which has no such section',
        "sim/world.py:1: cites 'DESIGN.md', outside the repository",
        "sim/world.py:1: cites docs/sim.md, which does not exist",
    ]


def test_the_kernel_and_the_simulator_import_without_circles():
    assert import_cycles(ROOT, ("agent", "sim")) == []


def test_the_circle_check_finds_circles_however_they_are_hidden(tmp_path):
    root = _tree(tmp_path, {
        "agent/codec.py": "from .script import ActionScript\n",
        "agent/script.py": "def check():\n    from .types import check_formula\n",     # inside a function
        "agent/types.py": "import yaml\nfrom minidiarc.agent import codec\n",
        "sim/truth.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from minidiarc.sim.world import World\n",
        "sim/world.py": "from minidiarc.sim.truth import GroundTruth\n",
        "sim/__init__.py": "from minidiarc.sim.world import World\n",              # a package's re-export: fine
        "sim/arm.py": "from minidiarc.sim import contact\n",                       # the module, not the package
        "sim/contact.py": "",
        "agent/evaluation/__init__.py": "from minidiarc.agent.evaluation.generator import generate\n",
        "agent/evaluation/generator.py": "from minidiarc.agent.evaluation import reference\n",
        "agent/evaluation/reference.py": "",
    })
    found = import_cycles(root, ("agent", "sim"))
    assert found == [
        "minidiarc.agent.codec -> minidiarc.agent.script (agent/codec.py:1) -> minidiarc.agent.types "
        "(agent/script.py:2) -> minidiarc.agent.codec (agent/types.py:2)",
        "minidiarc.sim.world -> minidiarc.sim.truth (sim/world.py:1) -> minidiarc.sim.world (sim/truth.py:3)",
    ], found


def test_no_module_is_loaded_under_two_names():
    for folder, package in FOLDERS.items():
        module = importlib.import_module(package)
        for info in pkgutil.walk_packages(module.__path__, prefix=package + "."):
            if not info.name.endswith("__main__"):
                importlib.import_module(info.name)
    assert twice_loaded(sys.modules, ROOT) == {}


def test_the_guard_refuses_a_folder_imported_by_its_own_name():
    import pytest
    with pytest.raises(ImportError, match="minidiarc.sim"):
        importlib.import_module("sim.world")
    assert "sim" not in sys.modules


def test_the_twice_loaded_check_sees_a_folder_imported_by_its_own_name():
    code = (
        "import sys; sys.path.insert(0, 'tests'); sys.path.insert(0, '.')\n"
        "import minidiarc.agent.terms, agent.terms\n"
        "from layout import twice_loaded; from pathlib import Path\n"
        "print(sorted(twice_loaded(sys.modules, Path('.'))))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert "terms.py" in out.stdout, out.stdout + out.stderr
