"""The print style of the paper stage's figures (figs. 3-8 and the release figure): one width, font
sizes readable at that width, and axis labels and numbers with their units in Unicode (µm, µN, mN, %).

Every figure is drawn at PRINT_WIDTH_IN, the width of a two-column page's text (17 cm), so its font
sizes are the printed ones: none below MIN_FONT_PT (tests/paper_figures_test.py checks both, with
figure_check.py's overlap and identical-panel checks).
"""
import capsim_runs as cr

PRINT_WIDTH_IN = 17.0 / 2.54          # 17 cm
MIN_FONT_PT = 8.0                     # the smallest text of any figure, printed at PRINT_WIDTH_IN
FONT_PT = 8.5                         # tick labels, legends, panel titles
LABEL_PT = 9.0                        # axis labels, the figure's title
PAD_IN = 0.07                         # constrained layout's space around each panel (5 pt)

# Units as printed; the keys are the ASCII spellings the scripts used before.
UNITS = {"um": "\u00b5m", "uN": "\u00b5N", "mN": "mN", "N": "N", "%": "%", "N/m": "N/m", "Pa": "Pa", "kPa": "kPa", "MPa": "MPa",
         "deg": "\u00b0", "s": "s", "m/s": "m/s"}

# Symbols of the paper's parameters, as mathtext.
KB = "$k_b$"
RMAX = "$r_\\mathrm{max}$"
R0 = "$r_0$"
H0 = "$H_0$"
DL = "\u0394L"
DISPLACEMENT = "displacement (% of $H_0$)"


def unit(name):
    """The printed spelling of a unit ('um' -> 'µm'); an unknown name is an error, not passed through."""
    if name not in UNITS:
        raise KeyError("plot_style: unit %r: expected one of %s" % (name, ", ".join(sorted(UNITS))))
    return UNITS[name]


def label(quantity, unit_name=None):
    """An axis label: 'quantity (unit)', e.g. label('plate force', 'mN')."""
    return quantity if unit_name is None else "%s (%s)" % (quantity, unit(unit_name))


def qty(value, unit_name, fmt="%.3g"):
    """A number with its unit: qty(31e0, 'um') -> '31 µm' (the value already in that unit)."""
    return (fmt % value) + ("" if unit_name == "deg" else " ") + unit(unit_name)


def force(newton, fmt="%.3g"):
    """A force in the unit that reads best: µN below 1 mN, mN above."""
    if abs(newton) < 1e-3:
        return qty(1e6 * newton, "uN", fmt)
    return qty(1e3 * newton, "mN", fmt)


def pressure_unit(pa):
    """(factor, unit) for pressures of magnitude PA: Pa below 1 kPa, kPa below 1 MPa, MPa above."""
    if abs(pa) < 1e3:
        return 1.0, "Pa"
    return (1e-3, "kPa") if abs(pa) < 1e6 else (1e-6, "MPa")


def pressure(pa, fmt="%.3g"):
    """A pressure in the unit of pressure_unit."""
    factor, u = pressure_unit(pa)
    return qty(factor * pa, u, fmt)


def minus(text):
    """Text with its hyphen-minus signs before digits as the typographic minus (U+2212)."""
    import re
    return re.sub(r"(?<![\w.])-(?=[\d.])", "\u2212", text)


def kb_rmax(kb, rmax):
    """'k_b = 4.67 N/m, r_max = 1.2 r0' in the figures' symbols."""
    return "%s = %g N/m, %s = %g %s" % (KB, kb, RMAX, rmax, R0)


def mode_note(mode, rundir=None):
    """capsim_runs.mode_note (the reading's name, the QUICK warning) with the units printed."""
    return cr.mode_note(mode, rundir).replace(" um", " " + UNITS["um"]).replace("dL =", DL + " =")


def nl_note(mode, rundir=None):
    """mode_note on a line of its own (empty at full resolution for the literal runs)."""
    note = mode_note(mode, rundir).strip()
    return "\n" + note if note else ""


def mpl():
    """matplotlib (Agg) with the print style: capsim_runs.mpl() and the font sizes above."""
    plt = cr.mpl()
    plt.rcParams.update({
        "font.size": FONT_PT, "axes.titlesize": FONT_PT, "axes.labelsize": LABEL_PT,
        "xtick.labelsize": FONT_PT, "ytick.labelsize": FONT_PT, "legend.fontsize": FONT_PT,
        "figure.titlesize": LABEL_PT, "legend.framealpha": 0.85, "savefig.dpi": 300,
        "savefig.bbox": "tight", "savefig.pad_inches": 0.03, "axes.titlepad": 4.0,
    })
    return plt


def figure(plt, height_cm, **kw):
    """A figure PRINT_WIDTH_IN wide and height_cm tall, laid out by matplotlib's constrained layout
    (which keeps titles, labels and legends apart and inside the canvas)."""
    from matplotlib.layout_engine import ConstrainedLayoutEngine
    fig = plt.figure(figsize=(PRINT_WIDTH_IN, height_cm / 2.54), **kw)
    fig.set_layout_engine(ConstrainedLayoutEngine(h_pad=PAD_IN, w_pad=PAD_IN))
    return fig


def freeze(fig):
    """Lay FIG out once, at its own dpi, and keep that layout: savefig (at another dpi, bbox 'tight')
    would otherwise lay it out again, a few pixels apart, and show what no check has seen."""
    fig.canvas.draw()
    fig.set_layout_engine("none")
    return fig
