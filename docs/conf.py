"""Sphinx configuration of switchsurf's documentation site.

``make docs`` builds it into ``docs/_build/html`` with warnings as errors.
Besides the settings, this file does six things at build time (each said
once here, used by every build, whether started by ``make docs`` or by
``sphinx-build`` directly):

1. copies every notebook of ``notebooks/`` into ``docs/course/`` (a glob, so
   a new chapter appears without editing anything here); myst-nb executes
   them during the build;
2. writes one page per public module of the package into
   ``docs/reference/generated/`` (autosummary writes the pages of the
   objects);
3. resolves references written with a module path to the object's public
   name (``switchsurf.track.TrackCurve`` is documented as
   ``switchsurf.TrackCurve``);
4. keeps ``|x|`` in docstrings as text (a norm, not a substitution);
5. checks that every name of ``switchsurf.__all__`` and every public module
   has its page, and that every widget a notebook shows carries its static
   snapshot (``switchsurf.course.widgets.Interactive``);
6. leaves the widgets' saved state out of the pages, which show the
   snapshots instead.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import shutil
import types
from pathlib import Path

from docutils.transforms import Transform

import switchsurf

DOCS = Path(__file__).resolve().parent
REPO = DOCS.parent

# ---------------------------------------------------------------- project

project = "switchsurf"
author = "the switchsurf authors"
copyright = "2026, the switchsurf authors (MIT licence)"
release = version = switchsurf.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_nb",
]

exclude_patterns = ["_build", "**.ipynb_checkpoints", "README.md"]
templates_path = ["_templates"]
# A reference that does not resolve is an error (with -W), so a renamed
# function cannot leave a dead link behind.
nitpicky = True
# Other projects' objects are named but not linked: the site is built without
# a network, so their inventories (intersphinx) cannot be fetched.
nitpick_ignore_regex = [(r"py:.*", r"(scipy|numpy|matplotlib|ipywidgets|IPython|nbformat|nbclient|dask"
                                 r"|concurrent|warnings)(\..*)?")]

# ---------------------------------------------------------------- HTML

html_theme = "pydata_sphinx_theme"
html_title = f"switchsurf {release}"
html_static_path = ["_static"]
html_css_files = ["switchsurf.css"]
html_favicon = "_static/favicon.svg"
html_context = {"default_mode": "light"}
html_last_updated_fmt = None
html_show_sourcelink = False
html_copy_source = False
html_theme_options = {
    "navbar_align": "left",
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
html_sidebars = {"index": [], "citing": []}

# The site is read without a network: MathJax is served from _static (the
# Makefile fetches the pinned npm package once; see
# docs/development/documentation.md).
mathjax_path = "vendor/mathjax/tex-svg-full.js"

# ---------------------------------------------------------------- API reference

autosummary_generate = True
autosummary_ignore_module_all = False
autodoc_default_options = {"members": False}
autodoc_typehints = "none"   # the numpydoc sections say the types, with shapes
autodoc_member_order = "bysource"
numpydoc_show_class_members = False   # the class template lists them, each with a page
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
# Every public name's docstring is validated as it is rendered, and -W makes a finding fail the build:
# a parameter without its entry (PR01), an entry without its parameter (PR02), entries out of order
# (PR03), a function that returns without a Returns section (RT01), no docstring (GL08).
# tests/test_docstrings.py runs the same checks on the same names, without a build.
numpydoc_validation_checks = {"PR01", "PR02", "PR03", "RT01", "GL08"}
numpydoc_validation_exclude = {r"\._[a-zA-Z]", r"\.__[a-z]+__$"}   # and, below, what is not ours

# ---------------------------------------------------------------- notebooks

nb_execution_mode = "force"          # every build runs every notebook in a fresh kernel
nb_execution_timeout = 120           # s per cell; the slowest takes about 10 s
nb_execution_raise_on_error = True   # a failing cell fails the build
nb_execution_show_tb = True
nb_execution_in_temp = False         # cwd: docs/course, beside the notebooks
nb_merge_streams = True
# Widgets are shown as the static snapshot switchsurf's Interactive offers
# (text/html), never as a widget view that would need the widget manager's
# JavaScript from a CDN and a kernel to do anything.
nb_mime_priority_overrides = [
    ("html", "application/vnd.jupyter.widget-view+json", None),
    ("html", "application/javascript", None),
]
nb_ipywidgets_js = {}
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
myst_dmath_double_inline = True


# ================================================================ 1. the course

COURSE = DOCS / "course"
NOTEBOOKS = REPO / "notebooks"


def copy_notebooks():
    """Copy notebooks/*.ipynb into docs/course/, leaving unchanged copies alone."""
    wanted = {p.name: p for p in sorted(NOTEBOOKS.glob("*.ipynb"))}
    for old in COURSE.glob("*.ipynb"):
        if old.name not in wanted:
            old.unlink()
    for name, src in wanted.items():
        dst = COURSE / name
        if not dst.exists() or dst.read_bytes() != src.read_bytes():
            shutil.copyfile(src, dst)
    return list(wanted)


COURSE_NOTEBOOKS = copy_notebooks()
# Each chapter carries a note on running it live (exact page names: the
# theme warns when a page matches two wildcard patterns).
html_theme_options["secondary_sidebar_items"] = {
    "**": ["page-toc"],
    **{f"course/{Path(name).stem}": ["run-live", "page-toc"] for name in COURSE_NOTEBOOKS},
}


# ================================================================ 2. module pages

GENERATED = DOCS / "reference" / "generated"


def _is_private(name):
    return any(part.startswith("_") for part in name.split("."))


def public_modules():
    """Every public module of the package, parents first (switchsurf itself excluded)."""
    names = [info.name for info in pkgutil.walk_packages(switchsurf.__path__, "switchsurf.")
             if not _is_private(info.name)]
    return sorted(names, key=lambda n: (n.count("."), n))


def module_members(module):
    """Public members of a module: its ``__all__``; without one, the classes and functions
    defined in it and the data it documents with ``#:`` comments."""
    if hasattr(module, "__all__"):
        names = list(module.__all__)
    else:
        from sphinx.pycode import ModuleAnalyzer

        names = [n for n, v in vars(module).items()
                 if not n.startswith("_") and (inspect.isclass(v) or inspect.isfunction(v))
                 and getattr(v, "__module__", None) == module.__name__]
        documented = ModuleAnalyzer.for_module(module.__name__).find_attr_docs()
        names += [n for (space, n) in documented if not space and not n.startswith("_") and n not in names]
    return [(n, getattr(module, n)) for n in names if not isinstance(getattr(module, n), types.ModuleType)]


def _key(obj, name):
    """What identifies a member across re-exports: the object itself for classes, functions and
    containers; the object and its name for numbers and strings (which may be shared by chance)."""
    if isinstance(obj, (int, float, str, bytes, bool, type(None))):
        return (id(obj), name)
    return id(obj)


def canonical_names(modules):
    """member key -> its public name: ``switchsurf.NAME`` for the names of ``switchsurf.__all__``,
    else the shortest module path whose members include it."""
    canon = {}
    for name in switchsurf.__all__:
        obj = getattr(switchsurf, name)
        if isinstance(obj, types.ModuleType):
            continue
        canon[_key(obj, name)] = f"switchsurf.{name}"
    for modname in modules:
        module = importlib.import_module(modname)
        for name, obj in module_members(module):
            canon.setdefault(_key(obj, name), f"{modname}.{name}")
    return canon


MODULES = public_modules()
CANON = canonical_names(MODULES)
TOP_LEVEL_MODULES = {name: getattr(switchsurf, name).__name__ for name in switchsurf.__all__
                     if isinstance(getattr(switchsurf, name), types.ModuleType)}


def not_ours_to_validate(modules):
    """Regexes of the class members numpydoc must not judge: those a public class inherits from outside
    switchsurf (a NamedTuple's ``count``, a widget's traits), whose docstrings are not ours, and data
    attributes, which are documented by ``#:`` comments numpydoc does not read; and a class's alias under
    another name (``plotting.SliceView``), whose ``#:`` comment points to the class's own page."""
    out = set()
    for modname in ["switchsurf"] + modules:
        for name, cls in module_members(importlib.import_module(modname)):
            if not inspect.isclass(cls):
                continue
            if cls.__name__ != name:
                out.add(rf"^{re.escape(modname)}\.{re.escape(name)}$")
            for k in dir(cls):
                owner = next((c for c in cls.__mro__ if k in vars(c)), None)
                if owner is None or k.startswith("_"):
                    continue
                value = vars(owner)[k]
                foreign = not owner.__module__.startswith("switchsurf")
                data = not (callable(value) or isinstance(value, (property, classmethod, staticmethod)))
                if foreign or data:
                    out.add(rf"\.{re.escape(name)}\.{re.escape(k)}$")
    return out


numpydoc_validation_exclude |= not_ours_to_validate(MODULES)


def canonical(modname, name, obj):
    return CANON.get(_key(obj, name), f"{modname}.{name}")


def write_module_pages():
    """One page per public module: its docstring, then its members — those documented
    here with a page each, those that have their page under their public name linked."""
    if GENERATED.exists():
        shutil.rmtree(GENERATED)
    GENERATED.mkdir(parents=True)
    for modname in MODULES:
        module = importlib.import_module(modname)
        here, elsewhere = [], []
        for name, obj in module_members(module):
            full = canonical(modname, name, obj)
            (here if full == f"{modname}.{name}" else elsewhere).append(full)
        subs = [m for m in MODULES if m.rpartition(".")[0] == modname]
        lines = [modname, "=" * len(modname), "", f".. automodule:: {modname}", "",
                 f".. currentmodule:: {modname}", ""]
        aliases = [f"``switchsurf.{k}``" for k, v in TOP_LEVEL_MODULES.items() if v == modname]
        if aliases:
            lines += [f"Also available as {', '.join(aliases)}.", ""]
        if here:
            lines += [".. rubric:: Documented here", "", ".. autosummary::", "   :toctree: .", ""]
            lines += [f"   {full.rpartition('.')[2]}" for full in here] + [""]
        if elsewhere:
            lines += [".. rubric:: Also here, documented under their public names", "",
                      ".. autosummary::", ""]
            lines += [f"   ~{full}" for full in elsewhere] + [""]
        if subs:
            lines += [".. rubric:: Modules", "", ".. currentmodule:: None", "", ".. autosummary::", ""]
            lines += [f"   {sub}" for sub in subs] + [""]
        (GENERATED / f"{modname}.rst").write_text("\n".join(lines), encoding="utf-8")
    # the list of all module pages, included by reference/index.rst
    listing = ["..", "   Written by docs/conf.py; not edited by hand.", "",
               ".. toctree::", "   :hidden:", ""]
    listing += [f"   generated/{m}" for m in MODULES]
    listing += ["", ".. currentmodule:: None", "", ".. autosummary::", ""]
    listing += [f"   {m}" for m in MODULES] + [""]
    (GENERATED / "modules.rst.inc").write_text("\n".join(listing), encoding="utf-8")


write_module_pages()


# ================================================================ 3. public names

def _import_path(path):
    """The object at a dotted path (modules, then attributes), or None."""
    parts = path.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None
        return obj
    return None


def public_name(path):
    """The documented name of the object at ``path``: the public name of the object or of
    the class that owns it (``...thesis.SwitchSurface.height`` -> ``switchsurf.SwitchSurface.height``)."""
    if _import_path(path) is None:
        return None
    parts = path.split(".")
    for i in range(len(parts), 0, -1):
        obj = _import_path(".".join(parts[:i]))
        if isinstance(obj, types.ModuleType):
            return ".".join([obj.__name__, *parts[i:]])
        key = _key(obj, parts[i - 1])
        if key in CANON:
            return ".".join([CANON[key], *parts[i:]])
    return None


def _page_object_module(docname):
    """Defining module of the object a generated API page documents (for its docstring's references)."""
    base = docname.rpartition("/")[2]
    if not docname.startswith("reference/generated/"):
        return None
    obj = _import_path(base)
    if obj is None:
        return None
    if isinstance(obj, types.ModuleType):
        return obj.__name__
    obj = getattr(obj, "fget", obj)
    return getattr(obj, "__module__", None)


def resolve_public_names(app, env, node, contnode):
    """A Python reference that Sphinx did not find: try the object's public name.

    The target is looked up, in order, in the reference's module and class,
    in the module that defines the object the page documents, as written,
    and under ``switchsurf.``; last, in any public module, if that gives one
    name only.
    """
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip(".~")
    mod, cls = node.get("py:module"), node.get("py:class")
    docname = node.get("refdoc") or env.docname
    near = []
    for m in filter(None, [mod, _page_object_module(docname)]):
        if cls:
            near.append(f"{m}.{cls}.{target}")
        near.append(f"{m}.{target}")
    near += [target, f"switchsurf.{target}"]
    head = target.partition(".")[0]
    anywhere = [f"{m}.{target}" for m in MODULES if hasattr(importlib.import_module(m), head)]
    domain = env.get_domain("py")

    def documented(candidates):
        names = dict.fromkeys(public_name(c) for c in candidates)
        return [n for n in names if n and n != node["reftarget"] and (n in domain.objects or n in domain.modules)]

    names = documented(near)
    if not names:
        names = documented(anywhere)
        if len(names) != 1:
            return None
    name = names[0]
    found = domain.resolve_xref(env, docname, app.builder, node["reftype"], name, node, contnode)
    if found is None:  # the role's type differs from the object's (:func: for a method)
        anys = domain.resolve_any_xref(env, docname, app.builder, name, node, contnode)
        found = anys[0][1] if anys else None
    return found


# ================================================================ 4. |x| in docstrings

class NormsAsText(Transform):
    """``|r_S × r_t|`` in a docstring is a norm, not a substitution: keep it as text.

    The docstrings are written to read well in ``help()``, where |x| is the
    usual notation for a norm or an absolute value; reStructuredText reads
    it as a substitution reference. A reference to a substitution that is
    not defined becomes the text it was written as (before docutils'
    ``Substitutions`` transform, priority 220, would report it).
    """

    default_priority = 219

    def apply(self):
        from docutils import nodes

        defined = set(self.document.substitution_defs) | set(self.document.substitution_names)
        for ref in list(self.document.findall(nodes.substitution_reference)):
            if ref["refname"] not in defined:
                ref.replace_self(nodes.Text(f"|{ref.astext()}|"))


# ================================================================ 5. checks

def check_public_names(app, env):
    """Every name of switchsurf.__all__ and every public module has a page."""
    from sphinx.util import logging

    log = logging.getLogger("switchsurf.docs")
    domain = env.get_domain("py")
    for name in switchsurf.__all__:
        obj = getattr(switchsurf, name)
        full = obj.__name__ if isinstance(obj, types.ModuleType) else f"switchsurf.{name}"
        if full not in domain.objects and full not in domain.modules:
            log.warning(f"switchsurf.{name} (in switchsurf.__all__) has no page in the API reference; "
                        "add it to docs/reference/index.rst")
    for modname in MODULES:
        if modname not in domain.modules:
            log.warning(f"module {modname} has no page in the API reference")


def check_widget_snapshots(app, doctree):
    """A widget output without a static snapshot would show as its repr on the site."""
    from docutils import nodes
    from sphinx.util import logging

    log = logging.getLogger("switchsurf.docs")
    for node in doctree.findall(nodes.container):
        if node.get("nb_element") != "mime_bundle":
            continue
        mimes = {child.get("mime_type") for child in node.children}
        if "application/vnd.jupyter.widget-view+json" in mimes and "text/html" not in mimes:
            log.warning("a widget without a static snapshot: build it with "
                        "switchsurf.course.widgets.Interactive (or give it a text/html representation)",
                        location=node)


def drop_widget_state(app, pagename, templatename, context, doctree):
    """The site shows snapshots, not live widgets: leave out the widgets' saved state."""
    scripts = context.get("script_files")
    if scripts:
        context["script_files"] = [s for s in scripts
                                   if "widget-state+json" not in str(getattr(s, "attributes", {}).get("type", ""))]


def setup(app):
    app.add_transform(NormsAsText)
    app.connect("missing-reference", resolve_public_names)
    app.connect("env-check-consistency", check_public_names)
    app.connect("doctree-read", check_widget_snapshots)
    app.connect("html-page-context", drop_widget_state, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
