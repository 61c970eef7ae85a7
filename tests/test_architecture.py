"""The package's layers, read from its source: imports go one way, and no module imports itself round.

    core (errors, rotation, track, polynomials, splines, profile, segments, railhead, ...)
      → surfaces
        → contact, io, export
          → course
            → cli

A module may import from its own layer and the layers before it, never from a
later one; the core, the surfaces, contact, io and export import neither
matplotlib nor ipywidgets nor IPython (only the course draws and wires
widgets); no module imports the package root ``switchsurf`` (which gathers
everything); and the module import graph has no cycle. Every import counts,
also one inside a function: a lazy import upward is still upward.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "switchsurf"

#: Layer of each top-level module or sub-package; anything new must be placed here.
LAYERS = {
    "errors": 0, "rotation": 0, "track": 0, "polynomials": 0, "splines": 0, "profile": 0, "segments": 0, "railhead": 0,
    "pattern": 0, "rules": 0, "progress": 0, "validate": 0, "files": 0, "cleaning": 0, "smoothing": 0,
    "surfaces": 1,
    "contact": 2, "io": 2, "export": 2,
    "course": 3,
    "cli": 4, "__main__": 4,
}
LAYER_NAMES = ["core", "surfaces", "contact/io/export", "course", "cli"]
#: Third-party packages only the course (and the cli) may import.
FRONT_END = ("matplotlib", "ipywidgets", "IPython", "ipykernel", "nbformat", "nbclient")


def module_sources(root=PACKAGE):
    """{module name: source text} of every module of the package."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path.read_text(encoding="utf-8")
    return out


def imports_of(name, source, is_package):
    """(imported module, line) of every import in a module, relative ones resolved."""
    base = name.split(".") if is_package else name.split(".")[:-1]
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                stem = base[: len(base) - node.level + 1]
                mod = ".".join(stem + ([node.module] if node.module else []))
            else:
                mod = node.module
            found.append((mod, node.lineno))
            # "from . import x" / "from .pkg import mod": the names may be modules
            found += [(f"{mod}.{alias.name}", node.lineno) for alias in node.names]
    return found


def layer_of(module):
    parts = module.split(".")
    if parts[0] != "switchsurf" or len(parts) == 1:
        return None
    return LAYERS.get(parts[1])


def check(sources):
    """Every violation of the rules above, as readable lines (empty when the layout is sound)."""
    problems, graph = [], {}
    packages = {n for n in sources if any(m.startswith(n + ".") for m in sources)}
    for name, src in sources.items():
        own = layer_of(name)
        graph[name] = set()
        if name == "switchsurf":
            continue                                   # the public face gathers every layer
        if own is None:
            problems.append(f"{name}: in no layer; add its top-level name to LAYERS")
            continue
        for mod, line in imports_of(name, src, name in packages):
            top = mod.split(".")[0]
            if top in FRONT_END and own < LAYERS["course"]:
                problems.append(f"{name}:{line} imports {mod} ({LAYER_NAMES[own]} must not draw or "
                                "need a notebook front end)")
            if top != "switchsurf":
                continue
            if mod == "switchsurf":
                problems.append(f"{name}:{line} imports the package root switchsurf; import the module needed")
                continue
            if mod not in sources:
                continue                               # a name imported from a module, not a module
            graph[name].add(mod)
            theirs = layer_of(mod)
            if theirs is not None and theirs > own:
                problems.append(f"{name}:{line} imports {mod}: {LAYER_NAMES[own]} must not import "
                                f"from {LAYER_NAMES[theirs]}")
    # a module's parent package is imported with it: only cycles between distinct modules count
    for name in graph:
        graph[name] = {m for m in graph[name] if not name.startswith(m + ".") and m != name}
    problems += [f"import cycle: {' -> '.join(c)}" for c in _cycles(graph)]
    return problems


def _cycles(graph):
    """One cycle per strongly connected component with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp) + [sorted(comp)[0]])

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_package_keeps_its_layers():
    problems = check(module_sources())
    assert not problems, "\n".join(problems)


def test_every_layer_is_populated():
    layers = {layer_of(n) for n in module_sources()} - {None}
    assert layers >= {0, 1, 2, 3, 4}


def test_the_check_catches_what_it_forbids():
    """Planted faults: an upward import (also a lazy one), a front end in the core, the package
    root, a module in no layer and a cycle are each reported."""
    sources = {
        "switchsurf": "",
        "switchsurf.track": "def f():\n    from .course import plotting\n",
        "switchsurf.course": "",
        "switchsurf.course.plotting": "import matplotlib\n",
        "switchsurf.splines": "import matplotlib.pyplot as plt\nimport switchsurf\n",
        "switchsurf.surfaces": "",
        "switchsurf.surfaces.a": "from . import b\n",
        "switchsurf.surfaces.b": "from .a import thing\n",
        "switchsurf.stray": "",
    }
    text = "\n".join(check(sources))
    assert "switchsurf.track:2 imports switchsurf.course.plotting: core must not import from course" in text
    assert "switchsurf.splines:1 imports matplotlib.pyplot" in text
    assert "switchsurf.splines:2 imports the package root" in text
    assert "switchsurf.stray: in no layer" in text
    assert "import cycle: switchsurf.surfaces.a -> switchsurf.surfaces.b -> switchsurf.surfaces.a" in text
    assert "switchsurf.course.plotting" not in text.replace("imports switchsurf.course.plotting", "")


@pytest.mark.parametrize("modules", ["switchsurf.surfaces, switchsurf.io", "switchsurf"])
def test_importing_the_library_loads_no_front_end(modules):
    """``import switchsurf.surfaces, switchsurf.io`` (and the package) load neither matplotlib
    nor ipywidgets: checked in a fresh interpreter, through sys.modules."""
    code = (f"import sys, {modules}\n"
            "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('matplotlib', 'ipywidgets', 'IPython'))\n"
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "", f"import {modules} loaded {out}"


# ====================================================================== the house rules

#: Longest library function, in lines of code (not blank, comment or docstring lines).
MAX_FUNCTION_LINES = 80


def _code_lines(node, source_lines):
    """Lines of code of a function: its lines less blanks, comments and its docstring."""
    doc = set()
    first = node.body[0] if node.body else None
    if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str):
        doc = set(range(first.lineno, first.end_lineno + 1))
    return sum(1 for ln in range(node.lineno, node.end_lineno + 1)
               if ln not in doc and source_lines[ln - 1].strip() and not source_lines[ln - 1].strip().startswith("#"))


def long_functions(sources, limit=MAX_FUNCTION_LINES):
    """``module: function has N lines of code`` for every function longer than ``limit``."""
    out = []
    for name, src in sources.items():
        lines = src.splitlines()
        for node in ast.walk(ast.parse(src)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = _code_lines(node, lines)
                if n > limit:
                    out.append(f"{name}: {node.name} has {n} lines of code (at most {limit})")
    return out


def _private(name):
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _resolve(name, node, packages):
    base = name.split(".") if name in packages else name.split(".")[:-1]
    if not node.level:
        return node.module
    return ".".join(base[: len(base) - node.level + 1] + ([node.module] if node.module else []))


def private_reaches(sources):
    """Every private name of one switchsurf module imported, or reached as ``module._name``, by another."""
    packages = {n for n in sources if any(m.startswith(n + ".") for m in sources)}
    out = []
    for name, src in sources.items():
        tree = ast.parse(src)
        modules = {}                                    # local names bound to switchsurf modules
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                mod = _resolve(name, node, packages) or ""
                if not mod.startswith("switchsurf"):
                    continue
                for alias in node.names:
                    if f"{mod}.{alias.name}" in sources:
                        modules[alias.asname or alias.name] = f"{mod}.{alias.name}"
                    elif _private(alias.name) and mod != name:
                        out.append(f"{name}:{node.lineno} imports {alias.name} from {mod}")
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and _private(node.attr) and isinstance(node.value, ast.Name) \
                    and modules.get(node.value.id, name) != name:
                out.append(f"{name}:{node.lineno} reaches {modules[node.value.id]}.{node.attr}")
    return out


_MUTATORS = {"append", "extend", "update", "add", "pop", "clear", "insert", "remove", "setdefault", "discard",
             "popitem", "sort", "reverse"}
_CONTAINERS = (ast.List, ast.Dict, ast.Set, ast.ListComp, ast.DictComp, ast.SetComp)


def _module_state(tree):
    """Names bound at module level to a mutable container (a list, dict or set)."""
    state = set()
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else \
            [node.target] if isinstance(node, ast.AnnAssign) and node.value is not None else []
        value = getattr(node, "value", None)
        mutable = isinstance(value, _CONTAINERS) or (
            isinstance(value, ast.Call) and isinstance(value.func, ast.Name)
            and value.func.id in ("dict", "list", "set", "defaultdict", "Counter", "OrderedDict"))
        if mutable:
            state |= {t.id for t in targets if isinstance(t, ast.Name)}
    return state


#: Module-level containers a function may fill, each with why: a registry written once, at import.
REGISTRIES = {
    ("switchsurf.surfaces.readers", "_readers"): "the readers io registers when it is imported, so that "
                                                 "SwitchSurface.from_slices needs no upward import",
}


def mutated_module_state(sources, registries=REGISTRIES):
    """Every place a function rebinds (``global``) or mutates a module-level list, dict or set
    (the ``registries`` excepted)."""
    out = []
    for name, src in sources.items():
        tree = ast.parse(src)
        state = {v for v in _module_state(tree) if (name, v) not in registries}
        for fn in ast.walk(tree):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            params = {a.arg for a in fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs}
            shared = state - params
            for node in ast.walk(fn):
                if isinstance(node, ast.Global):
                    out.append(f"{name}:{node.lineno} {fn.name} declares global {', '.join(node.names)}")
                targets = node.targets if isinstance(node, ast.Assign) else \
                    [node.target] if isinstance(node, ast.AugAssign) else []
                for t in targets:
                    if isinstance(t, (ast.Subscript, ast.Attribute)) and isinstance(t.value, ast.Name) \
                            and t.value.id in shared:
                        out.append(f"{name}:{node.lineno} {fn.name} assigns into {t.value.id}")
                if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
                        and node.func.attr in _MUTATORS and isinstance(node.func.value, ast.Name) \
                        and node.func.value.id in shared:
                    out.append(f"{name}:{node.lineno} {fn.name} calls {node.func.value.id}.{node.func.attr}()")
    return out


@pytest.mark.parametrize("rule", [private_reaches, long_functions, mutated_module_state],
                         ids=["private names", "long functions", "module state"])
def test_the_house_rules_hold(rule):
    """No private name reached across modules, no function over 80 lines of code, no module-level
    state mutated by a function (but the one registry, :data:`REGISTRIES`): each count is 0."""
    found = rule(module_sources())
    assert not found, "\n".join(found)


def test_the_house_rules_catch_what_they_forbid():
    """Planted faults of each kind are reported; their lawful neighbours are not."""
    long_body = "\n".join(f"    x{i} = {i}" for i in range(81))
    sources = {
        "switchsurf.track": "from .splines import _helper, make_spline\nfrom . import splines\n"
                            "def f():\n    return splines._kind, splines.make_spline\n",
        "switchsurf.splines": "def _helper():\n    return _kind\n_kind = 1\ndef make_spline():\n    return _helper()\n",
        "switchsurf.rotation": f"def long():\n    '''Doc.\n\n    More doc.\n    '''\n{long_body}\n"
                               "def short():\n    # a comment\n\n    return 1\n",
        "switchsurf.errors": "_STATS = {'calls': 0}\nCACHE = []\nNAMES = ('a',)\n"
                             "def count(items=CACHE):\n    _STATS['calls'] += 1\n    CACHE.append(1)\n"
                             "    mine = {}\n    mine['x'] = 1\n"
                             "def rebind():\n    global NAMES\n    NAMES = ()\n"
                             "def own(CACHE):\n    CACHE.append(2)\n",
    }
    reaches = "\n".join(private_reaches(sources))
    assert "switchsurf.track:1 imports _helper from switchsurf.splines" in reaches
    assert "switchsurf.track:4 reaches switchsurf.splines._kind" in reaches
    assert "make_spline" not in reaches and "switchsurf.splines:" not in reaches
    longs = long_functions(sources)
    assert longs == ["switchsurf.rotation: long has 82 lines of code (at most 80)"]
    state = "\n".join(mutated_module_state(sources, registries={}))
    assert "count assigns into _STATS" in state and "count calls CACHE.append()" in state
    assert "rebind declares global NAMES" in state
    assert "mine" not in state and "own calls" not in state
