"""paper/scripts/render_key.py on made-up images laid out as `capsim render` lays out its colour bar
(render/overlay.cpp): the key panel is cut off at one margin left of the bar's frame and the bar's
colours come back bottom first; an image without a bar is an error. The real renderer's images go
through it in tests/paper_figures_test.py. Run by tests/paper_scripts_test.py."""
import unittest

import numpy as np

import render_key as rk


def rendered(w=700, h=700, bar=True):
    img = np.ones((h, w, 3))
    img[200:500, 50:400] = (0.4, 0.4, 0.45)                     # the scene
    if bar:
        font = rk._font_px(w, h)                                 # 17 px at 700 x 700
        margin = max(3, font * 2 // 3)
        panel_x = w - 120
        x, top, height = panel_x + margin, 60, 420
        img[top - 1:top + height + 1, x - 1] = np.array(rk.KEY_TEXT_RGB) / 255
        img[top - 1:top + height + 1, x + font] = np.array(rk.KEY_TEXT_RGB) / 255
        img[top - 1, x - 1:x + font + 1] = np.array(rk.KEY_TEXT_RGB) / 255
        img[top + height, x - 1:x + font + 1] = np.array(rk.KEY_TEXT_RGB) / 255
        ramp = np.linspace(1.0, 0.0, height)                     # top = high end of the range
        img[top:top + height, x:x + font] = np.stack([ramp, 0 * ramp, 1 - ramp], axis=1)[:, None, :]
        return img, panel_x
    return img, None


def with_legend(w=800, h=800, colours=((0.2, 0.4, 0.9), (0.9, 0.5, 0.2), (0.5, 0.5, 0.55))):
    """An image with the species legend of --color type: framed squares of the font's size, a margin apart."""
    img = np.ones((h, w, 3))
    img[200:600, 50:500] = (0.4, 0.4, 0.45)
    font = rk._font_px(w, h)                                     # 19 px at 800 x 800
    margin = max(3, font * 2 // 3)
    panel_x = w - 100
    x, y = panel_x + margin, margin
    for c in colours:
        img[y:y + font, x:x + font] = c
        img[y, x:x + font] = img[y + font - 1, x:x + font] = np.array(rk.KEY_TEXT_RGB) / 255
        img[y:y + font, x] = img[y:y + font, x + font - 1] = np.array(rk.KEY_TEXT_RGB) / 255
        img[y + 4:y + font - 4, x + font + 8:x + font + 30] = np.array(rk.KEY_TEXT_RGB) / 255   # "label"
        y += font + margin
    return img, panel_x, np.array(colours)


class Legend(unittest.TestCase):
    def test_legend_cut_off_and_colours_read(self):
        img, panel_x, colours = with_legend()
        scene, found = rk.split_legend(img)
        self.assertEqual(scene.shape, (800, panel_x, 3))
        np.testing.assert_allclose(found, colours)

    def test_no_legend_is_an_error(self):
        img, _ = rendered()                                      # a colour bar, no species legend
        with self.assertRaises(ValueError):
            rk.split_legend(img)


class Split(unittest.TestCase):
    def test_key_cut_off_and_colours_read(self):
        img, panel_x = rendered()
        scene, colours = rk.split(img)
        self.assertEqual(scene.shape, (700, panel_x, 3))
        np.testing.assert_array_equal(scene, img[:, :panel_x])
        self.assertEqual(len(colours), 420)
        np.testing.assert_allclose(colours[0], (0.0, 0.0, 1.0))          # bottom: low end
        np.testing.assert_allclose(colours[-1], (1.0, 0.0, 0.0))         # top: high end
        self.assertTrue(np.all(np.diff(colours[:, 0]) > 0))

    def test_no_bar_is_an_error(self):
        img, _ = rendered(bar=False)
        with self.assertRaises(ValueError):
            rk.split(img)

    def test_font_size_as_the_renderer(self):
        self.assertEqual(rk._font_px(700, 700), 17)
        self.assertEqual(rk._font_px(1000, 650), 16)
        self.assertEqual(rk._font_px(200, 200), 9)


if __name__ == "__main__":
    unittest.main()
