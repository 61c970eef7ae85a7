"""pyproject.toml and environment.yml list the same dependencies."""

import pathlib
import re
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: PyPI name -> conda-forge name where they differ
CONDA_NAME = {}


def _name(req):
    return re.split(r"[<>=!~ \[;]", req.strip(), maxsplit=1)[0].lower()


def test_environment_yml_lists_the_same_dependencies():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = {_name(r) for r in meta["dependencies"]}
    for extra in meta["optional-dependencies"].values():
        wanted |= {_name(r) for r in extra}
    text = (ROOT / "environment.yml").read_text()
    listed = set()
    for line in text.split("dependencies:", 1)[1].splitlines():
        m = re.match(r"\s*-\s+([A-Za-z0-9_.\-]+)", line)
        if m and not line.strip().startswith("- -e") and m.group(1) not in ("pip:",):
            listed.add(m.group(1).lower())
    listed -= {"python", "pip"}
    wanted = {CONDA_NAME.get(n, n) for n in wanted}
    assert listed == wanted, f"only in pyproject: {wanted - listed}; only in environment.yml: {listed - wanted}"


def test_environment_yml_version_floors_match():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(meta["dependencies"]) + [r for e in meta["optional-dependencies"].values() for r in e]
    text = (ROOT / "environment.yml").read_text()
    for r in reqs:
        m = re.search(r">=\s*([0-9.]+)", r)
        if m:
            assert re.search(rf"-\s+{re.escape(_name(r))}\s*>=\s*{re.escape(m.group(1))}\b", text, re.I), r
