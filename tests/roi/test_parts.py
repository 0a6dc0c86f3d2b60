"""Geometric body parts on crafted silhouettes with a known layout."""

import cv2
import numpy as np
import pytest

from thermscout.roi import BodyParts, drop_parts, located_parts, locate_parts


def person(lying=False):
    """A 40x100 px upright figure: warm head disc, neck, clothed torso, two bare hands."""
    img = np.full((120, 80), 293.0, np.float32)
    cv2.rectangle(img, (25, 24), (55, 70), 303.0, -1)      # torso (clothing)
    cv2.rectangle(img, (28, 70), (52, 110), 302.0, -1)     # legs
    cv2.rectangle(img, (35, 16), (45, 24), 306.5, -1)      # neck
    cv2.circle(img, (40, 10), 7, 307.0, -1)                # head
    cv2.rectangle(img, (15, 26), (24, 55), 303.0, -1)      # arms
    cv2.rectangle(img, (56, 26), (65, 55), 303.0, -1)
    cv2.circle(img, (19, 58), 3, 306.0, -1)                # hands
    cv2.circle(img, (61, 58), 3, 306.0, -1)
    if lying:
        img = np.ascontiguousarray(np.rot90(img, -1))      # head now on the right
    mask = img > 298.0
    ys, xs = np.nonzero(mask)
    box = (int(xs.min()), int(ys.min()), int(np.ptp(xs) + 1), int(np.ptp(ys) + 1))
    return img, box, mask[box[1]: box[1] + box[3], box[0]: box[0] + box[2]]


def centre(b):
    return (b[0] + b[2] / 2, b[1] + b[3] / 2)


def test_upright_person():
    img, box, mask = person()
    p = locate_parts(img, box, mask)
    hx, hy = centre(p.head)
    assert abs(hx - 40) < 6 and hy < 14
    assert centre(p.neck)[1] > hy and centre(p.chest)[1] > centre(p.neck)[1]
    hands = sorted([centre(p.hand_left), centre(p.hand_right)])
    assert hands[0][0] == pytest.approx(19, abs=4) and hands[1][0] == pytest.approx(61, abs=4)
    assert all(h[1] == pytest.approx(58, abs=5) for h in hands)


def test_lying_person_head_at_the_warm_end():
    img, box, mask = person(lying=True)
    p = locate_parts(img, box, mask)
    # rot90(-1) of the upright image puts the head at column ~109, row 40
    hx, hy = centre(p.head)
    assert hx > 95 and abs(hy - 40) < 8
    assert centre(p.chest)[0] < hx


def test_without_mask_uses_otsu():
    img, box, _ = person()
    p = locate_parts(img, box, None)
    assert p.head is not None and centre(p.head)[1] < 16


def test_empty_box_gives_no_parts():
    img, _, _ = person()
    assert locate_parts(img, (500, 500, 10, 10)) == BodyParts()


def test_verifier_hook_can_drop_parts():
    img, box, mask = person()
    run = located_parts(verify=lambda image, parts: drop_parts(parts, "hand_left", "hand_right"))
    p = run(img, box, mask)
    assert p.head is not None and p.hand_left is None and p.hand_right is None
