"""Rerun recordings without a viewer: write ``.rrd`` files headless, read them back, show them anywhere.

:func:`open_recording` gives a :class:`rerun.RecordingStream` that is not the global one, spawns no
viewer, opens no network connection and writes nothing under ``$HOME``; the file appears at its
final path only when the block ends without an error, with the recording's blueprint (its layout:
which views, side by side or stacked, and what each view shows) stored in it, so any viewer opens it
laid out. :func:`read` loads a file into a :class:`RecordingContents` that tests query by entity
path and component, and whose :attr:`~RecordingContents.layout` is the blueprint read back.

:func:`show` displays a recording in a notebook or the book: the live rerun widget in a running
JupyterLab, the rerun web viewer in a book page served over http, and a static picture of the
recording (:mod:`article_kit.recording_preview`) everywhere else. :func:`viewer_assets` is the folder
of web-viewer files the book serves from ``_static/rerun/``; they come from the installed, pinned
``rerun-notebook`` package, never from the web.
"""
from __future__ import annotations

import base64
import contextlib
import functools
import html
import io
import json
import os
import shutil
import urllib.parse
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

os.environ.setdefault("RERUN_NOTEBOOK_ASSET", "serve-local")

import rerun as rr  # noqa: E402
import rerun.blueprint as rrb  # noqa: E402

from article_kit import paths  # noqa: E402
from article_kit.files import atomic_write, sweep, write_atomic  # noqa: E402
from article_kit.paths import relative  # noqa: E402

#: Container kinds of the blueprint, by the number rerun stores (``ContainerKind``).
CONTAINER_KINDS = {1: "tabs", 2: "horizontal", 3: "vertical", 4: "grid"}


def blueprint(root: rrb.Container | rrb.View, *, timeline: str, fps: float | None = None) -> rrb.Blueprint:
    """The blueprint every recording of the collection uses around its own layout ``root``.

    The blueprint and selection panels start collapsed (the views get the room, a book column is
    narrow), and the time panel is the compact play bar of ``timeline``, playing in a loop at ``fps`` steps per second for
    a sequence timeline (rerun's default otherwise), so the recording plays as soon as it opens.
    """
    return rrb.Blueprint(root, rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
                         rrb.TimePanel(state="collapsed", timeline=timeline, fps=fps, play_state="playing",
                                       loop_mode="all"))


@contextlib.contextmanager
def open_recording(path: str | Path, application_id: str,
                   layout: rrb.Blueprint | None = None) -> Iterator[rr.RecordingStream]:
    """A recording stream saved to ``path`` when the ``with`` block ends, atomically
    (:func:`article_kit.files.atomic_write`: an error or SIGTERM in the block leaves no file).

    ``application_id`` names the recording in the viewer (letters, digits, ``_`` and ``-``; a ``/``
    is turned into ``_``). The recording id is derived from the file name, so that re-exporting a
    recording does not invent a new identity. ``layout`` (see :func:`blueprint`) is stored in the
    file and made active, so the viewer opens the recording laid out.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path) as tmp:
        open(tmp, "xb").close()  # an unwritable folder is an OSError naming the file, not rerun's error
        rec = rr.RecordingStream(application_id.replace("/", "_"), recording_id=path.stem)
        rec.save(tmp)
        if layout is not None:
            rec.send_blueprint(layout, make_active=True, make_default=True)
        yield rec
        rec.flush()
        rec.disconnect()


@dataclass(frozen=True)
class View:
    """A view of the blueprint read back: ``kind`` is rerun's class (``"TimeSeries"``, ``"2D"``,
    ``"TextLog"``...), ``entities`` the recording's entity paths its query selects."""

    kind: str
    name: str
    origin: str
    query: tuple[str, ...]
    entities: tuple[str, ...]
    bounds: tuple[float, float, float, float] | None = None  # a 2D view's (x0, x1, y0, y1), view coordinates


@dataclass(frozen=True)
class Container:
    """A container of the blueprint read back: ``kind`` is ``horizontal``, ``vertical``, ``grid`` or
    ``tabs``; ``shares`` the relative sizes of its children (empty: equal)."""

    kind: str
    children: tuple[Container | View, ...]
    shares: tuple[float, ...] = ()


@dataclass(frozen=True)
class Layout:
    """A recording's blueprint: the root container and the time panel's timeline."""

    root: Container | View
    timeline: str | None

    def views(self) -> list[View]:
        """Every view, depth first, left to right."""
        out: list[View] = []

        def walk(node: Container | View) -> None:
            if isinstance(node, View):
                out.append(node)
            else:
                for child in node.children:
                    walk(child)
        walk(self.root)
        return out

    def view(self, name: str) -> View:
        """The view called ``name``."""
        for v in self.views():
            if v.name == name:
                return v
        raise KeyError(f"no view {name!r} in the layout; it has {[v.name for v in self.views()]}")


@dataclass
class RecordingContents:
    """What a recording holds, for tests: entities, their rows and their component values.

    Attributes:
        application_id: the application id stored in the file.
        entity_paths: every entity path with data (``"/robot/estimate"``; internal ``/__`` paths left out).
        timelines: the names of the timelines used (``"frame"``, ``"time"``...), without ``log_time``.
        layout: the blueprint stored in the file (``None`` if it has none).
    """

    application_id: str
    entity_paths: list[str]
    timelines: list[str]
    _batches: dict[str, list[Any]]
    layout: Layout | None = field(default=None)

    def _entity(self, entity_path: str) -> list[Any]:
        key = entity_path if entity_path.startswith("/") else "/" + entity_path
        if key not in self._batches:
            raise KeyError(f"no entity {entity_path!r} in the recording; it has {self.entity_paths}")
        return self._batches[key]

    def row_count(self, entity_path: str) -> int:
        """The number of rows (log calls) stored for an entity, static rows included."""
        return sum(b.num_rows for b in self._entity(entity_path))

    def components(self, entity_path: str) -> list[str]:
        """The component columns of an entity, e.g. ``["Points2D:positions", "Points2D:colors"]``."""
        names = {n for b in self._entity(entity_path) for n in b.schema.names}
        return sorted(n for n in names if ":" in n and not n.startswith("rerun.") and not n.startswith("RecordingInfo"))

    def rows(self, entity_path: str, component: str, timeline: str | None = None) -> list[tuple[Any, Any]]:
        """``(time, value)`` for every logged value of one component, static rows first (time ``None``),
        then in order of ``timeline`` (default: the first timeline the entity uses)."""
        static: list[tuple[Any, Any]] = []
        timed: list[tuple[Any, Any]] = []
        for b in self._entity(entity_path):
            if component not in b.schema.names:
                continue
            values = b.column(component).to_pylist()
            names = [timeline] if timeline else self.timelines
            key = next((t for t in names if t in b.schema.names), None)
            if key is None and any(t in b.schema.names for t in self.timelines):
                continue  # logged on other timelines only
            keys = b.column(key).to_pylist() if key else [None] * len(values)
            for k, v in zip(keys, values):
                if v is not None:
                    (static if k is None else timed).append((k, v))
        timed.sort(key=lambda kv: kv[0])
        return static + timed

    def column(self, entity_path: str, component: str) -> list[Any]:
        """Every logged value of one component, in time order of the first timeline.

        ``component`` is ``"Archetype:field"`` as listed by :meth:`components`, e.g.
        ``"Scalars:scalars"``; each row gives one Python list (a batch of values), so a scalar series
        reads as ``[[1.0], [2.0], ...]``.
        """
        rows = self.rows(entity_path, component)
        if not rows and component not in self.components(entity_path):
            raise KeyError(f"entity {entity_path!r} has no component {component!r}; "
                           f"it has {self.components(entity_path)}")
        return [v for _, v in rows]

    def latest(self, entity_path: str, component: str) -> Any:
        """The value a viewer shows at the end of the recording: the last logged one (or ``None``)."""
        rows = self.rows(entity_path, component) if component in self.components(entity_path) else []
        return rows[-1][1] if rows else None

    def times(self, entity_path: str, timeline: str) -> list[Any]:
        """The values of ``timeline`` at which an entity was logged, sorted."""
        out = []
        for b in self._entity(entity_path):
            if timeline in b.schema.names:
                out.extend(b.column(timeline).to_pylist())
        return sorted(out)


def _matches(query: Sequence[str], origin: str, entity: str) -> bool:
    """Whether rerun's entity-path filter ``query`` (``+ /a/**``, ``- /a/b``, ``$origin``) keeps ``entity``.

    The most specific matching rule decides (an exact path beats a subtree; a longer path beats a
    shorter one; on a tie, exclusion wins), as in rerun's ``EntityPathFilter``.
    """
    best: tuple[int, int, bool] | None = None
    for raw in query:
        for line in raw.splitlines():
            rule = line.strip()
            if not rule:
                continue
            keep = not rule.startswith("-")
            rule = rule.lstrip("+-").strip().replace("$origin", origin.rstrip("/") or "")
            rule = "/" + rule.strip("/") if rule not in ("/**", "**") else "/**"
            if rule.endswith("/**"):
                base = rule[:-3] or "/"
                hit = base == "/" or entity == base or entity.startswith(base + "/")
                rank = (len(base), 0, not keep)
            else:
                hit = entity == rule
                rank = (len(rule), 1, not keep)
            if hit and (best is None or rank > best):
                best = rank
    return best is not None and not best[2]


def _read_layout(reader: Any, entities: list[str]) -> Layout | None:
    stores = reader.blueprints()
    if not stores:
        return None
    parts: dict[str, dict[str, Any]] = {}
    for chunk in reader.stream(store=stores[-1]).to_chunks():
        batch = chunk.to_record_batch()
        fields = parts.setdefault(chunk.entity_path, {})
        for name in batch.schema.names:
            if ":" in name:
                values = [v for v in batch.column(name).to_pylist() if v is not None]
                if values:
                    fields[name.split(":", 1)[1]] = values[-1]
    root_id = parts.get("/viewport", {}).get("root_container")
    if root_id is None:
        return None

    def node(path: str) -> Container | View:
        f = parts.get(path, {})
        if path.startswith("/view/"):
            origin = (f.get("space_origin") or ["/"])[0]
            query = tuple(parts.get(path + "/ViewContents", {}).get("query") or ["$origin/**"])
            box = (parts.get(path + "/VisualBounds2D", {}).get("range") or [None])[0]
            bounds = (*box["x_range"], *box["y_range"]) if box else None
            return View(kind=(f.get("class_identifier") or [""])[0], name=(f.get("display_name") or [""])[0],
                        origin=origin, query=query,
                        entities=tuple(e for e in entities if _matches(query, origin, e)), bounds=bounds)
        kind = CONTAINER_KINDS.get((f.get("container_kind") or [0])[0], "?")
        shares = f.get("col_shares") if kind == "horizontal" else f.get("row_shares")
        return Container(kind, tuple(node("/" + c.lstrip("/")) for c in f.get("contents") or []),
                         tuple(float(s) for s in shares or ()))

    import uuid
    root = node(f"/container/{uuid.UUID(bytes=bytes(root_id[0]))}")
    timeline = (parts.get("/time_panel", {}).get("timeline") or [None])[0]
    return Layout(root, timeline)


def read(path: str | Path) -> RecordingContents:
    """Load an ``.rrd`` file written by :func:`open_recording` (or any rerun 0.41 recording)."""
    from rerun.chunk import RrdReader

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no recording at {relative(path)}")
    reader = RrdReader(path)
    stores = reader.recordings()
    if not stores:
        raise ValueError(f"{relative(path)} holds no recording")
    batches: dict[str, list[Any]] = {}
    timelines: set[str] = set()
    for chunk in reader.stream(store=stores[0]).to_chunks():
        if chunk.entity_path.startswith("/__"):
            continue
        batches.setdefault(chunk.entity_path, []).append(chunk.to_record_batch())
        timelines.update(t for t in chunk.timeline_names if t != "log_time")
    entities = sorted(batches)
    return RecordingContents(stores[0].application_id, entities, sorted(timelines), batches,
                             _read_layout(reader, entities))


# --- the web viewer for the book ------------------------------------------------------------------

#: JavaScript run before the viewer starts: the viewer may fetch from the page's own server (and the
#: notebook widget's asset server), nothing else; its start-up check for a newer rerun release is
#: answered here with the pinned version instead of asking api.github.com.
GUARD_JS = """\
function guardNetwork(allowed) {
  const origins = new Set([location.origin, ...allowed]);
  if (window.__articleKitRerunGuard) { origins.forEach((o) => window.__articleKitRerunGuard.add(o)); return; }
  window.__articleKitRerunGuard = origins;
  const fetch = window.fetch.bind(window);
  window.fetch = (input, init) => {
    const href = typeof input === "string" || input instanceof URL ? String(input) : input.url;
    const url = new URL(href, location.href);
    if (url.href === "https://api.github.com/repos/rerun-io/rerun/releases/latest") {
      return Promise.resolve(new Response(JSON.stringify({ tag_name: "%(version)s" }),
        { status: 200, headers: { "Content-Type": "application/json" } }));
    }
    if (!window.__articleKitRerunGuard.has(url.origin) && url.protocol !== "data:" && url.protocol !== "blob:") {
      return Promise.reject(new TypeError(`article_kit: ${url.origin} is not fetched, the reader may be offline`));
    }
    return fetch(input, init);
  };
}
"""

#: The ES module the book's pages load from ``_static/rerun/mount.js``: it drives the notebook
#: widget's own ``render({model, el})`` with a small stand-in for the Jupyter widget model.
MOUNT_JS = """\
// Mount the rerun web viewer over a recording's static stand-in (article_kit.recording.show).
// Written by article_kit.recording.viewer_assets(); the viewer is rerun-notebook's widget.js.
const VERSION = "%(version)s";
const BASE = new URL(".", import.meta.url);
""" + GUARD_JS + """
function fakeModel(state, onMessage) {
  return {
    get: (key) => state[key],
    set: (key, value) => { state[key] = value; },
    on: () => {},
    off: () => {},
    send: (msg) => onMessage(msg),
    save_changes: () => {},
  };
}

export async function mount(box) {
  if (box.dataset.rerunState === "loading" || box.dataset.rerunState === "shown") return;
  guardNetwork([]);
  box.dataset.rerunState = "loading";
  const rrd = new URL(box.dataset.rerunRrd, location.href).href;
  const { default: widget } = await import(new URL("widget.js", BASE).href);
  const holder = document.createElement("div");
  holder.className = "article-kit-rerun-viewer";
  holder.style.cssText = "position:absolute;inset:0;visibility:hidden";
  box.append(holder);
  // If the recording never opens (no WebGL, a broken file), say so; the picture stays in place.
  setTimeout(() => { if (box.dataset.rerunState === "loading") box.dataset.rerunState = "failed"; }, 180000);
  await new Promise((resolve) => {
    const onMessage = (msg) => {
      if (typeof msg !== "string" || box.dataset.rerunState === "shown") return;
      let event;
      try { event = JSON.parse(msg); } catch { return; }
      if (event.type !== "recording_open") return;
      requestAnimationFrame(() => requestAnimationFrame(() => {
        holder.style.visibility = "visible";
        const still = box.querySelector("img");
        if (still) still.style.visibility = "hidden";
        box.dataset.rerunApplication = event.application_id || "";
        box.dataset.rerunState = "shown";
        resolve();
      }));
    };
    const model = fakeModel({
      _url: rrd, _width: "auto", _height: Number(box.dataset.rerunHeight || 500),
      _panel_states: {}, _fallback_token: null, _theme: "light",
    }, onMessage);
    widget.render({ model, el: holder });
  });
}
"""

#: The inline script after each stand-in: it mounts the viewer only in the book (a Sphinx page, whose
#: ``<html>`` carries ``data-content_root``) served over http(s); elsewhere the picture stays.
_LOADER = """<script>(function () {
  var box = document.getElementById(%(id)s), root = document.documentElement.dataset.content_root;
  if (!box || root === undefined || !/^https?:$/.test(location.protocol)) return;
  box.dataset.rerunRrd = root + "recordings/%(name)s.rrd";
  import(new URL(root + "_static/rerun/mount.js", location.href).href)
    .then(function (m) { return m.mount(box); })
    .catch(function () { box.dataset.rerunState = "static"; });
})();</script>"""


def viewer_assets() -> Path:
    """The rerun web viewer as a folder for the book to copy to ``build/book/_static/rerun/``.

    Layout (every file from the installed, pinned ``rerun-notebook`` package, plus one of ours)::

        widget.js           the viewer's JavaScript (the notebook widget, an ES module)
        re_viewer_bg.wasm   the viewer itself (loaded relative to widget.js)
        widget.css          the widget's style sheet
        mount.js            :data:`MOUNT_JS`: mounts the viewer over a stand-in (see :func:`show`)
        VERSION             the rerun version the files come from

    The book also needs each recording at ``build/book/recordings/<name>.rrd`` (relative to the page:
    pages are ``build/book/<notebook-stem>.html``). The folder is ``build/cache/rerun_viewer``, written
    on the first call and again when the installed rerun version changes.
    """
    import importlib.util

    spec = importlib.util.find_spec("rerun_notebook")  # not imported: that would start its asset server
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError("the rerun-notebook package is not installed (see environment.txt)")
    static = Path(list(spec.submodule_search_locations)[0]) / "static"
    version = rr.__version__
    dest = paths.CACHE / "rerun_viewer"
    mount = MOUNT_JS % {"version": version}
    stamp = dest / "VERSION"
    if stamp.is_file() and stamp.read_text() == version and (dest / "mount.js").read_text() == mount:
        return dest
    dest.mkdir(parents=True, exist_ok=True)
    sweep(dest)
    for name in ("widget.js", "re_viewer_bg.wasm", "widget.css"):
        with atomic_write(dest / name) as tmp:
            shutil.copyfile(static / name, tmp)
    write_atomic(dest / "mount.js", mount)
    write_atomic(stamp, version)
    return dest


# --- showing a recording ------------------------------------------------------------------------

@functools.cache
def widget_class() -> type:
    """The live notebook widget: ``rerun_notebook.Viewer`` with :data:`GUARD_JS` run before it.

    Its JavaScript is the installed package's ``widget.js``, served by the package's own local asset
    server (``RERUN_NOTEBOOK_ASSET=serve-local``); the wrapper only adds the network guard, so the
    widget in JupyterLab fetches nothing beyond that server either.
    """
    with contextlib.redirect_stdout(io.StringIO()):
        import rerun_notebook

    esm = rerun_notebook.ESM_MOD
    if not (isinstance(esm, str) and esm.startswith(("http://", "https://"))):
        return rerun_notebook.Viewer  # RERUN_NOTEBOOK_ASSET=inline: the package's module as it is
    parts = urllib.parse.urlsplit(esm)
    code = (GUARD_JS % {"version": rr.__version__}
            + f"guardNetwork([{json.dumps(f'{parts.scheme}://{parts.netloc}')}]);\n"
            + f"export {{ default }} from {json.dumps(esm)};\n")
    return type("GuardedViewer", (rerun_notebook.Viewer,), {"_esm": code, "__module__": __name__})


def _caption(name: str) -> str | None:
    from article_kit import export

    return next((e.caption for e in export.recordings() if e.name == name), None)


class RecordingOutput:
    """A recording as one notebook output (see :func:`show`)."""

    def __init__(self, path: Path, width: int, height: int, alt: str | None, live: bool) -> None:
        from article_kit.recording_preview import describe, preview_png

        self.path = path
        self.name = path.stem
        self.width, self.height = width, height
        contents = read(path)
        self.alt = alt or describe(contents, self.name)
        self.caption = _caption(self.name)
        self.png = preview_png(contents, width, height)
        self.viewer = self._viewer() if live else None

    def _viewer(self) -> Any:
        try:
            widget = widget_class()
        except ImportError:
            return None
        viewer = widget(width="auto", height=self.height)  # the notebook column's width
        viewer.send_rrd(self.path.read_bytes())  # queued until the widget says it is ready
        return viewer

    def html(self) -> str:
        """The ``text/html`` output: the stand-in and the script that mounts the viewer in the book."""
        b64 = base64.b64encode(self.png).decode("ascii")
        box = f"rerun-{self.name}"
        return (f'<div id="{box}" class="article-kit-recording" data-rerun-name="{self.name}" '
                f'data-rerun-state="static" data-rerun-height="{self.height}" '
                f'style="position:relative;width:{self.width}px;max-width:100%;'
                f'aspect-ratio:{self.width} / {self.height}">'
                f'<img src="data:image/png;base64,{b64}" alt="{html.escape(self.alt, quote=True)}" '
                f'style="display:block;width:100%;height:100%"></div>'
                + _LOADER % {"id": json.dumps(box), "name": self.name})

    def text(self) -> str:
        """The ``text/plain`` output: what the recording holds and how to open it."""
        shown = relative(self.path)
        return (f"Recording {self.name}: {self.caption or self.alt}\n"
                f"View it with `make view FILE={shown}` (the web viewer at http://127.0.0.1:9090/, offline).")

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> tuple[dict, dict]:
        data: dict[str, Any] = {"text/html": self.html(), "image/png": base64.b64encode(self.png).decode("ascii"),
                                "text/plain": self.text()}
        if self.viewer is not None:
            widget = self.viewer._repr_mimebundle_()
            widget = widget[0] if isinstance(widget, tuple) else widget
            data.update({k: v for k, v in widget.items() if k != "text/plain"})
        meta = {"article_kit": {"recording": self.name, "caption": self.caption, "alt": self.alt},
                "image/png": {"width": self.width}}
        return data, meta


def output(path: str | Path, width: int = 900, height: int = 500, *, alt: str | None = None,
           live: bool = True) -> RecordingOutput:
    """The output :func:`show` displays, as an object (``_repr_mimebundle_``) for tests and the book."""
    return RecordingOutput(Path(path), width, height, alt, live)


def show(path: str | Path, width: int = 900, height: int = 500, *, alt: str | None = None,
         live: bool = True) -> None:
    """Display the recording at ``path`` in a notebook, ``width`` x ``height`` CSS pixels.

    One output with four representations, so that every reader sees the recording:

    - ``application/vnd.jupyter.widget-view+json``: the live rerun widget (:func:`widget_class`: the
      installed package's files, behind the same network guard as the book's viewer), for a running
      JupyterLab kernel. ``article_kit.nbtools`` strips it from saved notebooks. ``live=False``
      leaves it out.
    - ``text/html``: ``<div id="rerun-<name>" class="article-kit-recording" data-rerun-state=...>``
      holding the static stand-in ``<img alt=...>`` (a PNG data URI drawn by
      :mod:`article_kit.recording_preview` from the file itself, in the blueprint's layout), then an
      inline script. On a book page (Sphinx: ``<html data-content_root=...>``) served over http(s)
      the script loads ``_static/rerun/mount.js`` (:func:`viewer_assets`), which opens
      ``recordings/<name>.rrd`` (both relative to the book's root) in the rerun web viewer and lays
      the viewer over the picture once the recording is open. On ``file://``, in JupyterLab or
      wherever anything fails, the picture stays.
    - ``image/png`` and ``text/plain`` fallbacks (GitHub, an untrusted notebook, a terminal).

    For tests of the book: the container's ``data-rerun-state`` is ``static`` (the picture), then
    ``loading``, then ``shown`` once the viewer is mounted, has opened the recording and drawn it;
    ``data-rerun-application`` is then the recording's application id (e.g.
    ``article_kit_kalman_robot``). ``failed`` means the viewer did not open the recording within
    three minutes, and ``static`` again that ``mount.js`` could not be loaded; the picture stays in
    both cases. In headless Chromium with SwiftShader a viewer takes 20-40 s to reach ``shown``.

    The output metadata holds ``{"article_kit": {"recording": name, "caption": ..., "alt": ...}}``.
    Only the ``.rrd`` at ``path`` is needed (no ``build/`` tree); the picture is drawn from it when
    ``show`` runs. ``alt`` replaces the generated description of the picture.
    """
    from IPython.display import display

    display(output(path, width, height, alt=alt, live=live))


# --- viewing a recording on a machine without a desktop ------------------------------------------

def serve(path: str | Path, *, bind: str = "127.0.0.1", port: int = 9090) -> None:
    """Serve one recording in the rerun web viewer at ``http://<bind>:<port>/`` until interrupted.

    The page is the book's: the still picture, replaced by the viewer (:func:`viewer_assets`, the
    pinned package's files) once it has opened the recording; nothing is fetched from elsewhere.
    Forward the port to read it from another machine (``ssh -L 9090:127.0.0.1:9090 host``).
    """
    import functools
    import http.server
    import signal
    import tempfile

    path = Path(path).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"no recording at {relative(path)}")
    with tempfile.TemporaryDirectory(prefix="article_kit_view_") as tmp:
        site = Path(tmp)
        (site / "_static").mkdir()
        (site / "_static" / "rerun").symlink_to(viewer_assets(), target_is_directory=True)
        (site / "recordings").mkdir()
        (site / "recordings" / path.name).symlink_to(path)
        out = output(path, 1280, 720, live=False)
        (site / "index.html").write_text(
            f'<!doctype html><html lang="en" data-content_root="./"><head><meta charset="utf-8">'
            f'<title>{html.escape(out.name)}</title><link rel="icon" href="data:,"></head>'
            f'<body style="margin:8px;font-family:sans-serif"><p>{html.escape(out.caption or out.alt)}</p>'
            f'{out.html()}</body></html>')

        class Quiet(http.server.SimpleHTTPRequestHandler):
            def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 (the base class's name)
                pass

        def stop(signum: int, frame: Any) -> None:
            raise KeyboardInterrupt

        signal.signal(signal.SIGTERM, stop)  # `kill` cleans up the staging folder too
        handler = functools.partial(Quiet, directory=str(site))
        with http.server.ThreadingHTTPServer((bind, port), handler) as server:
            print(f"Serving {relative(path)} at http://{bind}:{server.server_address[1]}/ (Ctrl+C stops)", flush=True)
            try:
                server.serve_forever()
            except KeyboardInterrupt:
                pass


def main(argv: list[str] | None = None) -> int:
    """``python -m article_kit.recording FILE.rrd [--bind ADDR] [--port N]``: see :func:`serve`."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m article_kit.recording",
                                     description="Serve a recording in the rerun web viewer, offline.")
    parser.add_argument("file", type=Path, help="the .rrd file")
    parser.add_argument("--bind", default="127.0.0.1", help="address to listen on (default: 127.0.0.1)")
    parser.add_argument("--port", type=int, default=9090, help="port (default: 9090; 0 picks a free one)")
    args = parser.parse_args(argv)
    try:
        serve(args.file, bind=args.bind, port=args.port)
    except FileNotFoundError as err:
        parser.exit(2, f"{parser.prog}: error: {err}\n")
    return 0


if __name__ == "__main__":
    import sys

    from article_kit.recording import main as _main  # the package's module, not this __main__ copy

    sys.exit(_main())
