"""The key that `capsim render` draws at the right of an image (render/overlay.cpp): a colour bar, or
for `--color type` a legend of the species. Taken off the image so a figure can draw one matplotlib
colour bar or legend for all its panels at print font size: the renderer's key text is 2.4 % of the
image's height, some 3 pt once a panel is printed 5 cm wide.

The bar is found, not assumed: its frame is the only pair of image columns with a long vertical run of
the renderer's text colour (palette kText). The key's panel starts one margin left of it (the
renderer's margin(font_px)); its colours, read down the bar's left edge (clear of the tick marks), are
the colour map from the top of the range to the bottom.
"""
import numpy as np

KEY_TEXT_RGB = (20, 20, 20)      # render/colormap.hpp palette::kText
MIN_BAR_FRACTION = 0.3           # the bar spans 3/5 of the panel's height (render/overlay.cpp)


def _font_px(width, height):
    """render/overlay.cpp make_layout: the font size of an image of this size, pixels."""
    return int(min(max(int(np.floor(min(width, height) * 0.024 + 0.5)), 9), 64))


def _longest_runs(mask):
    """The longest vertical run of True in each column of MASK."""
    best = np.zeros(mask.shape[1], dtype=int)
    cur = np.zeros(mask.shape[1], dtype=int)
    for row in mask:
        cur = np.where(row, cur + 1, 0)
        best = np.maximum(best, cur)
    return best


def _run_start(column, length):
    """Where the first run of LENGTH True values of COLUMN starts."""
    cur = 0
    for i, v in enumerate(column):
        cur = cur + 1 if v else 0
        if cur == length:
            return i - length + 1
    raise ValueError("no run of %d" % length)


def split(rgb):
    """(the image without its key panel, the key's colours bottom to top as an (N, 3) float array).
    RGB: the rendered image as matplotlib reads it (floats in 0..1, RGB or RGBA). Raises ValueError
    when the image has no colour bar (a key of species, or no key)."""
    img = np.asarray(rgb)[..., :3]
    h, w, _ = img.shape
    ints = np.rint(img * 255).astype(int)
    frame = np.all(np.abs(ints - np.array(KEY_TEXT_RGB)) <= 1, axis=2)
    runs = _longest_runs(frame)
    cols = np.nonzero(runs >= MIN_BAR_FRACTION * h)[0]
    if len(cols) != 2 or runs[cols[0]] != runs[cols[1]] or cols[0] < 2 * w // 3 - _font_px(w, h):
        raise ValueError("no colour bar found at the right of the rendered image (%d x %d)" % (w, h))
    left, right = int(cols[0]), int(cols[1])
    top = _run_start(frame[:, left], int(runs[left]))
    bottom = top + int(runs[left]) - 1
    x = left + 1 + max(1, (right - left - 1) // 4)
    colours = img[top + 1:bottom, x][::-1].astype(float)
    margin = max(3, _font_px(w, h) * 2 // 3)
    return img[:, :max(1, left + 1 - margin)], colours


def split_legend(rgb, entries=3):
    """(the image without its species legend, the legend boxes' colours top to bottom as (N, 3)): the
    key of `--color type`, one framed square of the font's size per species shown (fluid, shell,
    plates, in that order), one margin apart. Raises ValueError when the image has no such legend."""
    img = np.asarray(rgb)[..., :3]
    h, w, _ = img.shape
    font = _font_px(w, h)
    margin = max(3, font * 2 // 3)
    ints = np.rint(img * 255).astype(int)
    frame = np.all(np.abs(ints - np.array(KEY_TEXT_RGB)) <= 1, axis=2)
    for x in range(2 * w // 3, w - font):
        starts = _runs_of(frame[:, x], font)
        if len(starts) >= entries and all(b - a == font + margin for a, b in zip(starts, starts[1:entries])):
            colours = np.array([img[y + font // 2, x + font // 2] for y in starts[:entries]], dtype=float)
            return img[:, :max(1, x - margin)], colours
    raise ValueError("no species legend found at the right of the rendered image (%d x %d)" % (w, h))


def _runs_of(column, length):
    """The starts of the runs of exactly LENGTH True values of COLUMN."""
    out, cur = [], 0
    for i, v in enumerate(list(column) + [False]):
        if v:
            cur += 1
        else:
            if cur == length:
                out.append(i - length)
            cur = 0
    return out


def colormap(colours, name="capsim render"):
    """A matplotlib colour map of the key's colours (bottom of the range first)."""
    from matplotlib.colors import ListedColormap
    return ListedColormap(colours, name=name)
