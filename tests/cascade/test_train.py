import numpy as np
import pytest

from thermscout.cascade.errors import CascadeError, ConfigError
from thermscout.cascade.train import NegativeImage, NegativeSampler, train_cascade

from .conftest import noise_images, squares


def test_tiny_task_reaches_requested_rates_on_held_out_windows(tiny_task):
    res, held_pos, held_negs = tiny_task
    n_stages = len(res.cascade.stages)
    assert n_stages >= 2
    for rep in res.stages:
        assert rep.hit_rate >= 0.99  # every stage keeps the requested share of its positives
        assert rep.false_alarm <= 0.5
    # held-out: hit rate at least min_hit_rate**stages (small sampling slack), false alarms at
    # most max_false_alarm**stages per std-passing window
    hit = res.cascade.accepts(held_pos).mean()
    assert hit >= 0.99**n_stages - 0.02
    sampler = NegativeSampler(held_negs, 12, 12, rng=5)
    windows, gate, _ = sampler.collect(None, 20000)
    fa = res.cascade.accepts(windows).mean() * gate
    target = 0.5**8  # max_false_alarm ** stages requested
    assert res.final_acceptance <= target or n_stages == 8
    assert fa <= max(target, 0.5**n_stages) * 1.5
    # acceptance of fresh negatives falls stage by stage (bootstrapping works)
    acc = [r.acceptance for r in res.stages] + [res.final_acceptance]
    assert all(b < a for a, b in zip(acc, acc[1:]))


def test_real_adaboost_also_trains():
    rng = np.random.default_rng(3)
    res = train_cascade(squares(200, rng), noise_images(6, rng), stages=2, boost="real",
                        n_neg=300, max_features=400)
    assert res.cascade.accepts(squares(200, np.random.default_rng(4))).mean() > 0.95


def test_no_positives():
    with pytest.raises(CascadeError, match="no positive"):
        train_cascade(np.zeros((0, 12, 12), np.uint8), noise_images(2, np.random.default_rng(0)))


def test_mixed_window_sizes():
    rng = np.random.default_rng(0)
    pos = list(squares(5, rng)) + list(squares(5, rng, size=(12, 16)))
    with pytest.raises(CascadeError, match="one size.*12x12.*12x16"):
        train_cascade(pos, noise_images(2, rng))


def test_negatives_smaller_than_window():
    rng = np.random.default_rng(0)
    negs = noise_images(2, rng) + [NegativeImage(np.zeros((8, 40), np.uint8))]
    with pytest.raises(CascadeError, match="1 negative image.*smaller than the 12x12 window"):
        train_cascade(squares(20, rng), negs)


def test_no_negatives_and_flat_positives():
    rng = np.random.default_rng(0)
    with pytest.raises(CascadeError, match="no negative images"):
        train_cascade(squares(20, rng), [])
    with pytest.raises(CascadeError, match="std > 10"):
        train_cascade(np.full((20, 12, 12), 90, np.uint8), noise_images(2, rng))


@pytest.mark.parametrize("kw, msg", [({"min_hit_rate": 1.5}, "min_hit_rate"),
                                     ({"max_false_alarm": 0.0}, "max_false_alarm"),
                                     ({"stages": 0}, "stages")])
def test_bad_options(kw, msg):
    rng = np.random.default_rng(0)
    with pytest.raises(ConfigError, match=msg):
        train_cascade(squares(20, rng), noise_images(2, rng), **kw)
