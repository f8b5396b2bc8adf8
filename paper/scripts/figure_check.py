"""What a print figure of the paper stage must pass (tests/paper_figures_test.py): no two texts overlap,
no text overlaps a panel other than its own or leaves the canvas, no text is smaller than
plot_style.MIN_FONT_PT at print width, and no two panels show the same rendered frame.

Boxes are matplotlib's: each text's window extent after a draw (fig.canvas.get_renderer(),
artist.get_window_extent(renderer)). A legend counts as one box (its own texts cannot collide),
a tick label only when its tick lies inside the axis' view. problems(fig) lists every failure in words.
"""
import numpy as np

import plot_style as ps

# Boxes sharing less than this (in pixels, each way) touch rather than overlap: anti-aliasing slack.
TOUCH_PX = 0.5


def _tick_texts(ax):
    out = []
    for axis in (ax.xaxis, ax.yaxis):
        lo, hi = sorted(axis.get_view_interval())
        slack = 1e-9 * max(1.0, abs(hi - lo))
        for tick in axis.get_major_ticks() + axis.get_minor_ticks():
            if not (lo - slack <= tick.get_loc() <= hi + slack):
                continue
            for t in (tick.label1, tick.label2):
                if t.get_visible() and t.get_text().strip():
                    out.append(t)
    return out


def _own_texts(ax):
    """The texts an axes draws outside its legend: title, axis labels, ticks, ax.text annotations."""
    texts = [ax.title, ax._left_title, ax._right_title] + list(ax.texts)
    if ax.axison:
        texts += [ax.xaxis.label, ax.yaxis.label, ax.xaxis.offsetText, ax.yaxis.offsetText] + _tick_texts(ax)
    return [t for t in texts if t.get_visible() and t.get_text().strip()]


def _figures(fig):
    """FIG and its subfigures, nested."""
    out = [fig]
    for sub in getattr(fig, "subfigs", []):
        out += _figures(sub)
    return out


def boxes(fig):
    """[(name, owner axes or None, Bbox)] of every visible text and legend of FIG, after a draw."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    out, seen = [], set()
    for f in _figures(fig):
        for t in [f._suptitle, f._supxlabel, f._supylabel] + list(f.texts):
            if t is not None and id(t) not in seen and t.get_visible() and t.get_text().strip():
                seen.add(id(t))
                out.append(("figure text %r" % t.get_text()[:40], None, t.get_window_extent(r), t))
        for leg in f.legends:
            out.append(("figure legend", None, leg.get_window_extent(r), leg))
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible():
            continue
        name = ax.get_title() or ax.get_label() or "axes %d" % k
        for t in _own_texts(ax):
            out.append(("%r of panel %r" % (t.get_text()[:40], name[:30]), ax, t.get_window_extent(r), t))
        leg = ax.get_legend()
        if leg is not None and leg.get_visible():
            out.append(("legend of panel %r" % name[:30], ax, leg.get_window_extent(r), leg))
    return out


def _overlap(a, b):
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w > TOUCH_PX and h > TOUCH_PX


def _inside(inner, outer):
    return (inner.x0 >= outer.x0 - TOUCH_PX and inner.x1 <= outer.x1 + TOUCH_PX
            and inner.y0 >= outer.y0 - TOUCH_PX and inner.y1 <= outer.y1 + TOUCH_PX)


def text_problems(fig):
    """Overlapping texts, texts over another panel, texts off the canvas."""
    found = boxes(fig)
    canvas = fig.bbox
    out = []
    for k, (na, axa, ba, _) in enumerate(found):
        if not _inside(ba, canvas):
            out.append("%s leaves the canvas (%s outside %s)" % (na, _fmt(ba), _fmt(canvas)))
        for nb, axb, bb, _ in found[k + 1:]:
            if _overlap(ba, bb):
                out.append("%s overlaps %s" % (na, nb))
    panels = [(ax, ax.get_window_extent()) for ax in fig.axes if ax.get_visible()]
    for na, axa, ba, _ in found:
        own = axa.get_window_extent() if axa is not None else None
        for ax, pb in panels:
            if ax is axa or (own is not None and _inside(own, pb)):
                continue          # its own panel, or the panel its own (inset) panel sits in
            if _overlap(ba, pb):
                out.append("%s overlaps panel %r" % (na, (ax.get_title() or ax.get_label())[:30]))
    return out


def font_problems(fig, min_pt=ps.MIN_FONT_PT):
    """Texts smaller than min_pt once the figure is printed PRINT_WIDTH_IN wide (wider figures shrink)."""
    scale = min(1.0, ps.PRINT_WIDTH_IN / fig.get_figwidth())
    out = []
    for name, _, _, artist in boxes(fig):
        texts = artist.get_texts() if hasattr(artist, "get_texts") else [artist]
        for t in texts:
            pt = t.get_fontsize() * scale
            if pt < min_pt - 1e-9:
                out.append("%s: %.1f pt at print width (%s at least)" % (name, pt, min_pt))
                break
    return out


def identical_panels(fig):
    """Pairs of panels that show the same RGB(A) image (a rendered frame), pixel for pixel."""
    shown = []
    for k, ax in enumerate(fig.axes):
        for im in ax.get_images():
            a = np.asarray(im.get_array())
            if a.ndim == 3:
                shown.append((ax.get_title() or "panel %d" % k, a))
    out = []
    for i, (na, a) in enumerate(shown):
        for nb, b in shown[i + 1:]:
            if a.shape == b.shape and np.array_equal(a, b):
                out.append("panels %r and %r show the same image" % (na[:30], nb[:30]))
    return out


def problems(fig):
    return text_problems(fig) + font_problems(fig) + identical_panels(fig)


def _fmt(b):
    return "[%.0f, %.0f] x [%.0f, %.0f] px" % (b.x0, b.x1, b.y0, b.y1)
