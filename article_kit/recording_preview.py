"""A still picture of a rerun recording, drawn with matplotlib from the ``.rrd`` file itself.

Where the rerun viewer cannot run (a ``file://`` page, GitHub, a notebook not yet run) the reader
sees this picture instead (:func:`article_kit.recording.show`). It follows the recording's blueprint:
the same containers side by side or stacked, one panel per view, each titled with the view's name:

- a time-series view draws every scalar series over the blueprint's timeline, named and coloured as
  the recording's ``SeriesLines`` say;
- a 2D view draws what the viewer shows at the end of the recording (within the view's visual
  bounds when the blueprint sets them): the static entities and the
  last logged value of every other one (points, boxes, line strips, arrows, a JPEG image), in
  rerun's 2D convention (x to the right, y down), or y up where a ``Transform3D`` on the way flips it;
- a text-log view prints the last lines of the log.

The same file gives the same picture: no clock, no randomness.
"""
from __future__ import annotations

import datetime as dt
import io
import textwrap
from typing import Any

import numpy as np
from matplotlib.figure import Figure, SubFigure

from article_kit.recording import Container, Layout, RecordingContents, View

#: Screen pixels per figure inch; the PNG is drawn at twice that for high-density screens.
PPI = 100
DENSITY = 2
_KIND_WORDS = {"TimeSeries": "time series", "2D": "2D view", "TextLog": "text log"}
_RC = {"font.size": 7.5, "axes.titlesize": 8, "axes.labelsize": 7, "xtick.labelsize": 6.5,
       "ytick.labelsize": 6.5, "legend.fontsize": 6.5, "axes.titleweight": "bold", "font.family": "DejaVu Sans"}


def _rgba(packed: Any) -> tuple[float, float, float, float]:
    """rerun's packed ``0xRRGGBBAA`` colour as a matplotlib RGBA tuple."""
    v = int(packed)
    return ((v >> 24) & 255) / 255, ((v >> 16) & 255) / 255, ((v >> 8) & 255) / 255, (v & 255) / 255


def _colors(values: Any, n: int, default: str = "#555555") -> list[Any]:
    if not values:
        return [default] * n
    cs = [_rgba(c) for c in values]
    return cs if len(cs) >= n else (cs * n)[:n]


def _time(value: Any) -> Any:
    if isinstance(value, dt.timedelta):
        return value.total_seconds()
    return value


def _leaf(entity: str) -> str:
    return entity.rstrip("/").rsplit("/", 1)[-1].replace("_", " ")


def series_name(contents: RecordingContents, entity: str) -> str:
    """The legend name of a scalar series: its ``SeriesLines`` name, or the entity's last part."""
    names = contents.latest(entity, "SeriesLines:names")
    return str(names[0]) if names else _leaf(entity)


def default_layout(contents: RecordingContents) -> Layout:
    """A layout for a recording without a blueprint: all scalars in one plot, the rest in one 2D view."""
    scalar = tuple(e for e in contents.entity_paths if "Scalars:scalars" in contents.components(e))
    other = tuple(e for e in contents.entity_paths if e not in scalar)
    views = [View("TimeSeries", "scalars", "/", ("/**",), scalar)] if scalar else []
    if other:
        views.append(View("2D", "scene", "/", ("/**",), other))
    timeline = contents.timelines[0] if contents.timelines else None
    return Layout(Container("horizontal", tuple(views)) if len(views) > 1 else views[0], timeline)


def describe(contents: RecordingContents, name: str) -> str:
    """Alt text for the picture: the recording's name and what each of its views shows."""
    layout = contents.layout or default_layout(contents)
    parts = []
    for v in layout.views():
        kind = _KIND_WORDS.get(v.kind, v.kind)
        if v.kind == "TimeSeries":
            what = ", ".join(dict.fromkeys(series_name(contents, e) for e in v.entities))
        else:
            what = ", ".join(dict.fromkeys(_leaf(e) for e in v.entities
                                           if set(contents.components(e)) - {"Transform3D:scale"}))
        parts.append(f"{v.name} ({kind}: {what})" if what else f"{v.name} ({kind})")
    steps = ""
    if layout.timeline:
        counts = [len(set(contents.times(e, layout.timeline))) for e in contents.entity_paths]
        steps = f" over {max(counts)} steps of {layout.timeline}" if counts and max(counts) else ""
    return f"Picture of the rerun recording {name}{steps}, at its end: " + "; ".join(parts) + "."


def _draw_series(ax: Any, contents: RecordingContents, view: View, timeline: str | None) -> None:
    drawn = 0
    for e in view.entities:
        if "Scalars:scalars" not in contents.components(e):
            continue
        rows = [(t, v) for t, v in contents.rows(e, "Scalars:scalars", timeline) if t is not None and v]
        if not rows:
            continue
        colors = contents.latest(e, "SeriesLines:colors")
        ax.plot([_time(t) for t, _ in rows], [float(v[0]) for _, v in rows], lw=1.0, ls="-",
                color=_colors(colors, 1, default=f"C{drawn % 10}")[0], label=series_name(contents, e))
        drawn += 1
    if drawn and all(isinstance(t, int) for line in ax.get_lines() for t in line.get_xdata()[:1]):
        from matplotlib.ticker import MaxNLocator

        ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # a sequence timeline: whole steps
    if drawn and drawn <= 10:
        ax.legend(loc="best", frameon=False, ncols=2 if drawn > 5 else 1)
    ax.set_xlabel(timeline or "")
    ax.grid(True, lw=0.3, alpha=0.5)


def _scale(contents: RecordingContents, entity: str) -> np.ndarray:
    """The product of the ``Transform3D`` scales (x, y) on the entity and its ancestors."""
    factor = np.ones(2)
    parts = entity.strip("/").split("/")
    for k in range(len(parts), 0, -1):
        path = "/" + "/".join(parts[:k])
        if path in contents.entity_paths and "Transform3D:scale" in contents.components(path):
            s = contents.latest(path, "Transform3D:scale")
            if s:
                factor *= np.asarray(s[0], dtype=float)[:2]
    return factor


def _draw_2d(ax: Any, contents: RecordingContents, view: View) -> None:
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Rectangle

    def latest(e: str, c: str) -> Any:
        return contents.latest(e, c) if c in contents.components(e) else None

    y_up = False
    for e in view.entities:
        s = _scale(contents, e)
        y_up = y_up or s[1] < 0
        s = np.abs(s)
        blob = latest(e, "EncodedImage:blob")
        if blob is not None:
            from PIL import Image

            img = np.asarray(Image.open(io.BytesIO(bytes(blob[0] if isinstance(blob[0], list) else blob))))
            h, w = img.shape[:2]
            ax.imshow(img, extent=(0, w * s[0], h * s[1], 0), interpolation="antialiased")
        strips = latest(e, "LineStrips2D:strips")
        if strips:
            segs = [np.asarray(p, dtype=float) * s for p in strips]
            ax.add_collection(LineCollection(segs, colors=_colors(latest(e, "LineStrips2D:colors"), len(segs)),
                                             linewidths=0.9))
            ax.update_datalim(np.concatenate(segs))
        centers = latest(e, "Boxes2D:centers")
        halves = latest(e, "Boxes2D:half_sizes")
        if halves:
            centers = centers or [[h[0], h[1]] for h in halves]
            colors = _colors(latest(e, "Boxes2D:colors"), len(halves))
            corners = []
            for c, h, col in zip(centers, halves, colors):
                (x0, y0), (bw, bh) = (np.asarray(c) - h) * s, np.asarray(h) * 2 * s
                ax.add_patch(Rectangle((x0, y0), bw, bh, facecolor=(*col[:3], 0.35), edgecolor=col, lw=0.6))
                corners += [(x0, y0), (x0 + bw, y0 + bh)]
            ax.update_datalim(corners)
        origins = latest(e, "Arrows2D:origins")
        vectors = latest(e, "Arrows2D:vectors")
        if vectors:
            o = np.asarray(origins or [[0.0, 0.0]] * len(vectors), dtype=float) * s
            v = np.asarray(vectors, dtype=float) * s
            for (x, y), (dx, dy), col in zip(o, v, _colors(latest(e, "Arrows2D:colors"), len(v))):
                ax.annotate("", xy=(x + dx, y + dy), xytext=(x, y),
                            arrowprops={"arrowstyle": "->", "color": col, "lw": 1.0})
            ax.update_datalim(np.concatenate([o, o + v]))
        points = latest(e, "Points2D:positions")
        if points:
            p = np.asarray(points, dtype=float) * s
            ax.scatter(p[:, 0], p[:, 1], s=12, color=_colors(latest(e, "Points2D:colors"), len(p)), zorder=3)
            labels = latest(e, "Points2D:labels") or []
            if len(labels) <= 8:
                for (x, y), text in zip(p, labels):
                    ax.annotate(str(text), (x, y), xytext=(2, 2), textcoords="offset points", fontsize=5.5)
    if view.bounds is not None:  # the blueprint's visual bounds, in view coordinates (y flipped if y_up)
        x0, x1, y0, y1 = view.bounds
        ax.set_xlim(x0, x1)
        ax.set_ylim((-y1, -y0) if y_up else (y1, y0))
        ax.set_aspect("equal", adjustable="box")
        return
    ax.autoscale_view()
    ax.set_aspect("equal", adjustable="box")
    if ax.yaxis_inverted() == y_up:
        ax.invert_yaxis()
    ax.tick_params(length=2)


def _draw_log(ax: Any, contents: RecordingContents, view: View, timeline: str | None, lines: int = 8) -> None:
    rows = []
    for e in view.entities:
        if "TextLog:text" in contents.components(e):
            rows += [(t, v[0] if isinstance(v, list) else v) for t, v in contents.rows(e, "TextLog:text", timeline)]
    rows.sort(key=lambda tv: (tv[0] is not None, tv[0]))
    text = "\n".join(textwrap.shorten(str(v), 140) for _, v in rows[-lines:])
    ax.text(0, 1, text, va="top", ha="left", fontsize=6, family="DejaVu Sans Mono", wrap=True,
            transform=ax.transAxes)
    ax.set_axis_off()


def _draw(fig: Figure | SubFigure, node: Container | View, contents: RecordingContents,
          timeline: str | None, width: float) -> None:
    """Draw ``node`` into ``fig``, which is ``width`` screen pixels wide."""
    if isinstance(node, View):
        ax = fig.add_subplot()
        ax.set_title(textwrap.fill(node.name, max(20, int(width / 6.5))), loc="left")
        if node.kind == "TimeSeries":
            _draw_series(ax, contents, node, timeline)
        elif node.kind == "2D":
            _draw_2d(ax, contents, node)
        elif node.kind == "TextLog":
            _draw_log(ax, contents, node, timeline)
        else:
            ax.set_axis_off()
        return
    children = node.children[:1] if node.kind == "tabs" else node.children
    if not children:
        return
    shares = list(node.shares) if len(node.shares) == len(children) else None
    widths = [width] * len(children)
    if node.kind == "vertical":
        subs = fig.subfigures(len(children), 1, height_ratios=shares, squeeze=False).ravel()
    elif node.kind == "grid":
        cols = int(np.ceil(np.sqrt(len(children))))
        rows = int(np.ceil(len(children) / cols))
        subs = fig.subfigures(rows, cols, squeeze=False).ravel()
        widths = [width / cols] * len(children)
    else:
        subs = fig.subfigures(1, len(children), width_ratios=shares, squeeze=False).ravel()
        weights = shares or [1.0] * len(children)
        widths = [width * w / sum(weights) for w in weights]
    for sub, child, w in zip(subs, children, widths):
        _draw(sub, child, contents, timeline, w)


def preview(contents: RecordingContents, width: int = 900, height: int = 500) -> Figure:
    """The picture of a recording, ``width`` x ``height`` screen pixels, laid out by its blueprint."""
    import matplotlib

    layout = contents.layout or default_layout(contents)
    timeline = layout.timeline or (contents.timelines[0] if contents.timelines else None)
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(width / PPI, height / PPI), layout="constrained")
        _draw(fig, layout.root, contents, timeline, width)
    return fig


def preview_png(contents: RecordingContents, width: int = 900, height: int = 500) -> bytes:
    """:func:`preview` as PNG bytes at :data:`DENSITY` device pixels per screen pixel."""
    import matplotlib

    buf = io.BytesIO()
    with matplotlib.rc_context(_RC):
        preview(contents, width, height).savefig(buf, format="png", dpi=PPI * DENSITY,
                                                 metadata={"Software": "article_kit"})
    return buf.getvalue()
