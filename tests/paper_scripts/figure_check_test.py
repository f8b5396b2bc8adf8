"""paper/scripts/figure_check.py, the print checks of the paper's figures, on made-up figures: a clean
one passes; overlapping titles, a text off the canvas, a small font and two panels showing the same
image are each caught (so tests/paper_figures_test.py, which runs the checks on the real figures, can
fail). And plot_style's units. Run by tests/paper_scripts_test.py."""
import unittest

import numpy as np

import figure_check as fc
import plot_style as ps

plt = ps.mpl()


def two_panels(height_cm=7.0):
    fig = ps.figure(plt, height_cm)
    return fig, fig.subplots(1, 2)


class Checks(unittest.TestCase):
    def tearDown(self):
        plt.close("all")

    def test_clean_figure_passes(self):
        fig, (a, b) = two_panels()
        for ax, t in zip((a, b), ("(a) left", "(b) right")):
            ax.plot([0, 1], [0, 1], label="line")
            ax.set_title(t)
            ax.set_xlabel(ps.label("displacement", "%"))
            ax.set_ylabel(ps.label("plate force", "uN"))
            ax.legend()
        fig.suptitle("a figure")
        ps.freeze(fig)
        self.assertEqual(fc.problems(fig), [])

    def test_overlapping_titles_are_caught(self):
        fig, (a, b) = two_panels()
        a.set_title("(a) a title far too long for its panel, running into the next one")
        b.set_title("(b) the title it runs into")
        ps.freeze(fig)
        found = fc.text_problems(fig)
        self.assertTrue(any("(a) a title" in p and "overlaps" in p and "(b) the title" in p for p in found), found)

    def test_legend_over_a_neighbour_is_caught(self):
        fig = plt.figure(figsize=(ps.PRINT_WIDTH_IN, 3))      # no layout engine to move it away
        a, b = fig.subplots(1, 2)
        a.plot([0, 1], [0, 1], label="a label long enough to cover the other panel entirely")
        a.legend(loc="upper left", bbox_to_anchor=(0.5, 1.0))
        fig.canvas.draw()
        self.assertTrue(any("legend" in p and "overlaps" in p for p in fc.text_problems(fig)))

    def test_text_off_the_canvas_is_caught(self):
        fig, (a, b) = two_panels()
        fig.text(0.9, 0.5, "this runs past the right edge of the figure")
        ps.freeze(fig)
        self.assertTrue(any("leaves the canvas" in p for p in fc.text_problems(fig)))

    def test_small_font_is_caught(self):
        fig, (a, b) = two_panels()
        a.set_title("tiny", fontsize=6)
        ps.freeze(fig)
        found = fc.font_problems(fig)
        self.assertEqual(len(found), 1, found)
        self.assertIn("6.0 pt", found[0])

    def test_wide_figure_prints_smaller(self):
        fig = plt.figure(figsize=(2 * ps.PRINT_WIDTH_IN, 3), layout="constrained")
        fig.add_subplot().set_title("10 pt on a figure twice the print width", fontsize=10)
        fig.canvas.draw()
        self.assertTrue(any("5.0 pt" in p for p in fc.font_problems(fig)))

    def test_identical_panels_are_caught(self):
        fig, (a, b) = two_panels()
        img = np.random.default_rng(1).random((20, 30, 3))
        a.imshow(img)
        b.imshow(img.copy())
        ps.freeze(fig)
        self.assertEqual(len(fc.identical_panels(fig)), 1)
        img2 = img.copy()
        img2[3, 4, 0] += 0.5
        b.images[0].set_data(img2)
        self.assertEqual(fc.identical_panels(fig), [])

    def test_ticks_outside_the_view_are_not_counted(self):
        fig, (a, b) = two_panels()
        a.plot([0, 1], [0, 1])
        a.set_xlim(0.25, 0.75)
        a.set_yticks([])
        ps.freeze(fig)
        shown = [t.get_text() for t in fc._tick_texts(a)]
        self.assertEqual(shown, ["0.3", "0.4", "0.5", "0.6", "0.7"])
        self.assertEqual(fc.problems(fig), [])


class Units(unittest.TestCase):
    def test_unicode_units(self):
        self.assertEqual(ps.label("diameter", "um"), "diameter (\u00b5m)")
        self.assertEqual(ps.force(1.147e-6), "1.15 \u00b5N")
        self.assertEqual(ps.force(2.3e-3), "2.3 mN")
        self.assertEqual(ps.pressure(1.33e5), "133 kPa")
        self.assertEqual(ps.mode_note("quick"), "  [QUICK resolution, \u0394L = 1.6 \u00b5m: not the paper's]")

    def test_unknown_unit_is_an_error(self):
        with self.assertRaises(KeyError):
            ps.label("x", "furlong")


if __name__ == "__main__":
    unittest.main()
