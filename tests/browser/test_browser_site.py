"""The documentation site as a reader sees it (``docs/_build/html``, built by ``make docs``).

The site is served on 127.0.0.1 (``site_server`` in conftest.py) and read in
headless Chromium:

* every chapter of the course has its page, and the page shows every figure
  the executed notebook drew, each image loaded (naturalWidth > 0), with its
  widgets as their snapshot in their initial state;
* the API page of ``SwitchSurface`` lists its methods, and each method's
  page lists its parameters;
* the search box finds ``height``;
* no page asks another host for anything or fails to load a resource, and
  no link that stays on the site is broken (every page is crawled, every
  ``href`` and ``src`` checked, anchors included).

Skipped, with a message, when the site has not been built.
"""

from __future__ import annotations

import inspect
import json
import re
import urllib.error
import urllib.parse
import urllib.request
from html.parser import HTMLParser

import numpy as np
import pytest

from conftest import REPO, SCREENSHOTS, SITE, UPDATE_TIMEOUT

#: The chapters of the course, by glob: a new notebook is checked without editing this file.
CHAPTERS = sorted(p.stem for p in (REPO / "notebooks").glob("*.ipynb"))
#: Executed copies of the notebooks that myst-nb wrote while building the site.
EXECUTED = SITE.parent / "jupyter_execute" / "course"
PAGE_TIMEOUT = 30_000  # ms, a static page and its images loaded


# ------------------------------------------------------------------ watching a page, counting figures

class Watch:
    """What a page asked for while it was open: requests to other hosts, failures, error statuses."""

    def __init__(self, page, site_url):
        self.host = urllib.parse.urlsplit(site_url).netloc
        self.problems: list[str] = []
        page.on("request", self._request)
        page.on("requestfailed", lambda r: self.problems.append(f"failed: {r.url} ({r.failure})"))
        page.on("response", lambda r: r.status >= 400 and self.problems.append(f"HTTP {r.status}: {r.url}"))

    def _request(self, request):
        parts = urllib.parse.urlsplit(request.url)
        if parts.scheme in ("http", "https", "ws", "wss") and parts.netloc != self.host:
            self.problems.append(f"another host asked: {request.url}")

    def check(self):
        assert not self.problems, "the page loaded what it should not, or failed to:\n" + "\n".join(self.problems)


@pytest.fixture
def site_page(page, site_server, request):
    """Open a site page in Chromium; every request it makes is watched."""
    watch = Watch(page, site_server.url)
    page.set_default_timeout(UPDATE_TIMEOUT)
    shots = SCREENSHOTS / re.sub(r"[^\w.-]+", "_", request.node.name)
    shots.mkdir(parents=True, exist_ok=True)

    def _open(rel):
        page.goto(site_server.page_url(rel), wait_until="load", timeout=PAGE_TIMEOUT)
        return page

    _open.watch, _open.shots, _open.page = watch, shots, page
    yield _open
    watch.check()


def images_of(page):
    """(src, naturalWidth, complete) of every image in the article, once all have finished loading."""
    page.wait_for_function("() => Array.from(document.images).every(i => i.complete)", timeout=PAGE_TIMEOUT)
    return page.locator("article.bd-article img").evaluate_all(
        "imgs => imgs.map(i => [i.getAttribute('src').slice(0, 80), i.naturalWidth, i.complete])")


def expected_figures(chapter):
    """How many images the page of ``chapter`` must show: one per figure output of the executed
    notebook, and every image inside a widget's snapshot (text/html outranks the PNG there)."""
    nb = json.loads((EXECUTED / f"{chapter}.ipynb").read_text())
    count = 0
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "text/html" in data:
                html = data["text/html"]
                count += len(re.findall(r"<img\b", "".join(html) if isinstance(html, list) else html))
            elif "image/png" in data or "image/svg+xml" in data:
                count += 1
    return count


# ------------------------------------------------------------------ the course

@pytest.mark.parametrize("chapter", CHAPTERS)
def test_course_page_shows_every_figure(site_page, chapter):
    page_file = SITE / "course" / f"{chapter}.html"
    assert page_file.is_file(), (f"notebooks/{chapter}.ipynb has no page on the site ({page_file}); "
                                 "rebuild it with `make docs`")
    page = site_page(f"course/{chapter}.html")
    expected = expected_figures(chapter)
    images = images_of(page)
    page.screenshot(path=str(site_page.shots / f"{chapter}.png"), full_page=True)
    broken = [img for img in images if not (img[2] and img[1] > 0)]
    assert not broken, f"{chapter}: images that did not load: {broken}"
    assert len(images) == expected, f"{chapter}: {len(images)} images shown, the notebook drew {expected}"
    # widgets: the snapshot, never a placeholder for a widget the page cannot draw
    text = page.locator("article.bd-article").inner_text()
    for placeholder in ("Interactive(children", "Error displaying widget", "Loading widget"):
        assert placeholder not in text, f"{chapter}: '{placeholder}' shown instead of the widget's snapshot"
    for snapshot in page.locator(".switchsurf-snapshot").all():
        assert snapshot.locator(".switchsurf-snapshot-controls li").count() >= 1
        assert snapshot.locator("pre, img").count() >= 1, f"{chapter}: an empty widget snapshot"


def test_every_widget_chapter_shows_a_snapshot(site_server):
    """Every chapter whose notebook displays a widget shows its snapshot (the pages are read as files)."""
    for chapter in CHAPTERS:
        source = (REPO / "notebooks" / f"{chapter}.ipynb").read_text()
        if "_widget(" in source or "Interactive(" in source:
            html = (SITE / "course" / f"{chapter}.html").read_text()
            assert 'class="switchsurf-snapshot"' in html, f"{chapter}: no widget snapshot on its page"


def test_node_interpolation_snapshot_is_the_initial_state(site_page):
    """Chapter 05 draws its widget at t = 0.5, S = 12 m and later sets t = 0.25, S = 15 m from code:
    the page shows the first state, and its point is SwitchSurface.local_point there."""
    import switchsurf as ss

    page = site_page("course/05-node-interpolation.html")
    snapshot = page.locator(".switchsurf-snapshot")
    assert snapshot.count() == 1
    controls = snapshot.locator(".switchsurf-snapshot-controls li").all_inner_texts()
    assert controls == ["segment = I", "t = 0.50", "S = 12.00"], controls
    text = snapshot.locator("pre").first.inner_text()
    line = next(ln for ln in text.splitlines() if ln.startswith("interpolated point:"))
    y, z = (float(v) for v in re.findall(r"= (-?\d+\.\d+) mm", line))
    track, sections = ss.demo.load()
    expected = 1000 * ss.SwitchSurface(track.right, sections).local_point(0, 0.5, 12.0)
    np.testing.assert_allclose([y, z], expected, atol=6e-5)
    snapshot.screenshot(path=str(site_page.shots / "snapshot.png"))


# ------------------------------------------------------------------ the API reference

def _public_methods(cls):
    return sorted(name for name, value in inspect.getmembers(cls)
                  if not name.startswith("_") and callable(value) and not inspect.isclass(value))


def test_switchsurface_page_lists_its_methods_with_their_parameters(site_page, site_server):
    import switchsurf as ss

    page = site_page("reference/generated/switchsurf.SwitchSurface.html")
    page.screenshot(path=str(site_page.shots / "SwitchSurface.png"), full_page=True)
    rows = page.locator("table.autosummary tr")
    listed = {}
    for row in rows.all():
        link = row.locator("a.reference").first
        if link.count():
            listed[link.inner_text().strip()] = (row.inner_text(), link.get_attribute("href"))
    methods = _public_methods(ss.SwitchSurface)
    missing = [m for m in methods if m not in listed]
    assert not missing, f"methods of SwitchSurface not listed on its page: {missing}"
    for name in methods:
        params = [p for p in inspect.signature(getattr(ss.SwitchSurface, name)).parameters if p != "self"]
        # the table shows the call (autosummary may shorten a long one) ...
        row_text, href = listed[name]
        assert re.search(rf"{name}\s*\(", row_text), f"{name}: no signature in its row: {row_text!r}"
        # ... and the method's own page lists every parameter
        url = urllib.parse.urljoin(site_server.page_url("reference/generated/"), href.split("#")[0])
        with urllib.request.urlopen(url, timeout=10) as r:
            html = r.read().decode()
        signature = re.search(r'<dt class="sig sig-object py"[^>]*id="[^"]*\.' + name + r'".*?</dt>', html, re.S)
        assert signature, f"{name}: no signature on {url}"
        shown = re.findall(r'<span class="n"><span class="pre">(\w+)</span></span>', signature.group(0))
        assert [p for p in params if p not in shown] == [], f"{name}: parameters {params}, the page shows {shown}"

    # a method page with its numpydoc sections, as a reader sees it
    page = site_page("reference/generated/switchsurf.SwitchSurface.height.html")
    signature = page.locator("dt.sig").first.inner_text()
    assert re.search(r"height\(S,\s*y,\s*\*,\s*gradient=False\)", signature), signature
    fields = page.locator("dl.field-list").first.inner_text()
    assert re.search(r"Parameters:?\s+S, y\s*:?\s*array_like", fields), fields
    assert "Returns" in fields


# ------------------------------------------------------------------ search

def test_search_box_finds_height(site_page):
    page = site_page("index.html")
    page.locator("button.search-button__button:visible").first.click()
    box = page.locator("#pst-search-dialog input[name='q']")
    box.fill("height")
    box.press("Enter")
    page.wait_for_url(re.compile(r"search\.html\?q=height"), timeout=PAGE_TIMEOUT)
    results = page.locator("#search-results ul.search li a")
    from playwright.sync_api import expect

    expect(results.first).to_be_visible(timeout=PAGE_TIMEOUT)
    hrefs = results.evaluate_all("links => links.map(a => a.getAttribute('href'))")
    page.screenshot(path=str(site_page.shots / "search-height.png"))
    assert any("switchsurf.SwitchSurface.height" in h for h in hrefs), hrefs[:20]


# ------------------------------------------------------------------ links

class _Links(HTMLParser):
    """The ids of a page and the (tag, attribute, value, rel) of its links and resources."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids, self.refs = set(), []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        for attr in ("href", "src"):
            if a.get(attr) is not None:
                self.refs.append((tag, attr, a[attr], a.get("rel", "")))


def _site_pages():
    """Every page the build wrote (the HTML files outside _static, which holds the theme's templates)."""
    return sorted(p.relative_to(SITE).as_posix() for p in SITE.rglob("*.html")
                  if p.relative_to(SITE).parts[0] not in ("_static", "_images"))


def _fetch(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return r.status, r.headers.get_content_type(), r.read()


def test_no_internal_link_is_broken(site_server):
    """Every page of the site (crawled from index.html, and every HTML file built), every href and
    src that stays on the site: the target answers 200, and an anchor exists on its page; no
    resource (script, stylesheet, image, icon) comes from another host."""
    base = site_server.url
    host = urllib.parse.urlsplit(base).netloc
    pages = {}                       # url -> parsed page
    queue = [f"{base}/index.html"] + [f"{base}/{rel}" for rel in _site_pages()]
    status = {}                      # url without fragment -> HTTP status (or error)
    problems = []

    def get(url):
        if url not in status:
            try:
                code, kind, body = _fetch(url)
            except urllib.error.HTTPError as e:
                code, kind, body = e.code, "", b""
            except (urllib.error.URLError, ValueError) as e:   # not a URL a browser could ask for
                code, kind, body = f"unusable ({e})", "", b""
            status[url] = code
            if code == 200 and kind == "text/html" and url not in pages:
                parser = _Links()
                parser.feed(body.decode("utf-8", errors="replace"))
                pages[url] = parser
                queue.append(url)
        return status[url]

    seen = set()
    while queue:
        url = queue.pop()
        if url in seen:
            continue
        if get(url) != 200 or url not in pages:
            continue
        seen.add(url)
        for tag, attr, ref, rel in pages[url].refs:
            if not ref or ref.startswith(("mailto:", "javascript:", "data:", "tel:")):
                continue
            target = urllib.parse.urljoin(url, ref)
            parts = urllib.parse.urlsplit(target)
            if parts.netloc != host:
                if attr == "src" or (tag == "link" and rel not in ("", "canonical")):
                    problems.append(f"{url}: {tag} {attr}={ref!r} loads from another host")
                continue
            doc = urllib.parse.urlunsplit((parts.scheme, parts.netloc, parts.path, "", ""))
            code = get(doc)
            if code != 200:
                problems.append(f"{url}: {tag} {attr}={ref!r} -> HTTP {code}")
            elif parts.fragment and doc in pages and not doc.endswith("/search.html"):
                anchor = urllib.parse.unquote(parts.fragment)
                if anchor not in pages[doc].ids:
                    problems.append(f"{url}: {tag} {attr}={ref!r}: no id {anchor!r} on {doc}")
    built = {f"{base}/{rel}" for rel in _site_pages()}
    assert built <= seen, f"pages not crawled: {sorted(built - seen)[:10]}"
    assert len(seen) > 50, f"only {len(seen)} pages crawled"
    assert not problems, f"{len(problems)} broken links or outside resources, e.g.:\n" + "\n".join(problems[:40])
