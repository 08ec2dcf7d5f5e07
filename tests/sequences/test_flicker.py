"""The flicker measure (flicker.py) on constructed frames whose answer is known by hand."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
import flicker  # noqa: E402


def square(h, w, x0, y0, size):
    m = np.zeros((h, w), bool)
    m[y0, x0:x0 + size] = m[y0 + size - 1, x0:x0 + size] = True
    m[y0:y0 + size, x0] = m[y0:y0 + size, x0 + size - 1] = True
    return m


def flat(h, w, dx=0.0, dy=0.0):
    return np.ones((h, w), np.float32), np.dstack([np.full((h, w), dx, np.float32), np.full((h, w), dy, np.float32)])


def test_a_line_that_moves_as_its_motion_says_does_not_flicker():
    a, b = square(60, 80, 10, 10, 30), square(60, 80, 15, 13, 30)
    p = flicker.pair(a, b, *flat(60, 80, 5, 3))
    assert p["vanished"] == 0 and p["appeared"] == 0
    assert p["len_a"] == p["len_b"] == 116


def test_a_line_that_moves_without_motion_flickers_on_the_edges_across_the_move():
    a, b = square(60, 80, 10, 10, 30), square(60, 80, 15, 10, 30)  # 5 px right, no motion given
    p = flicker.pair(a, b, *flat(60, 80))
    # Counted by hand (a: x 10..39, b: x 15..44, rows 10..39): a's left side is 5 px from
    # anything in b (30 px); a's right side lies within 2 px of b's corners only on rows 10-12
    # and 37-39 (24 px vanish); of the top and bottom rows only x = 11, 12 are more than 2 px from
    # b (x = 10 is a corner, already counted): 4 px. 30 + 24 + 4 = 58, and the same mirrored.
    assert p["vanished"] == 58 and p["appeared"] == 58, p


def test_a_segment_that_is_drawn_in_one_frame_only_is_counted_once_per_pixel():
    a = square(60, 80, 10, 10, 30)
    b = a.copy()
    a[50, 20:60] = True  # 40 px drawn in a, gone in b
    p = flicker.pair(a, b, *flat(60, 80))
    assert p["vanished"] == 40 and p["appeared"] == 0
    p = flicker.pair(b, a, *flat(60, 80))
    assert p["vanished"] == 0 and p["appeared"] == 40
    s = flicker.summarise([p])
    assert s["flicker_per_100px"] == pytest.approx(100 * 40 / ((116 + 156) / 2))


def test_the_line_moves_with_the_nearer_side_of_its_edge():
    # A line on the border between a near surface (left, moving 4 px right) and a far one
    # (right, still): the line moves with the near side, as a silhouette does.
    h, w = 40, 60
    a = np.zeros((h, w), bool)
    a[5:35, 30] = True
    depth = np.where(np.arange(w)[None, :] <= 30, 1.0, 5.0).astype(np.float32).repeat(h, 0)
    motion = np.zeros((h, w, 2), np.float32)
    motion[:, :31, 0] = 4
    b = np.zeros((h, w), bool)
    b[5:35, 34] = True
    p = flicker.pair(a, b, depth, motion)
    assert p["vanished"] == 0 and p["appeared"] == 0


def test_type_changes_are_counted_on_tracked_pixels_only():
    a = square(60, 80, 10, 10, 30)
    labels_a = np.where(a, 0, -1)
    labels_b = labels_a.copy()
    labels_b[10, :] = np.where(a[10, :], 2, -1)  # the top side (30 px) changes type
    p = flicker.pair(a, a, *flat(60, 80), labels_a, labels_b)
    assert p["tracked"] == 116 and p["changed"] == 30
    assert flicker.summarise([p])["type_flicker_pct"] == pytest.approx(100 * 30 / 116)
