"""Disorder samples: each sample scene is the scene's T = 0 points at the next disorder seed, a
scene that cannot have samples is refused with its key, and the spread is the samples' standard
deviation, over a scene's own samples only."""

import numpy as np
import pandas as pd
import pytest

from yielding.config import ConfigError, validate
from yielding.samples import estimate_inputs, sample_scenes, spread, with_samples

HAM = {"model": "hamiltonian", "params": {"L": 8}, "temperatures": [0, 0.01], "sigma": [0.5, 0.6, 0.7], "seed": 7}


def _config(**scene) -> dict:
    return validate({"scenes": {"ham": HAM | scene}, "figures": {}})


def _without(scene: dict, *keys) -> dict:
    return {k: v for k, v in scene.items() if k not in keys}


def test_each_sample_is_the_scenes_T0_points_at_the_next_disorder_seed():
    config = _config(disorder_samples=3, theory={"psi": 0.75, "inv_alpha": 0.5})
    own = config["scenes"]["ham"]
    samples = sample_scenes(config)
    assert list(samples) == ["ham__disorder_2", "ham__disorder_3"]
    for k, sample in enumerate(samples.values(), start=2):
        assert sample["params"]["disorder_seed"] == 7 + k - 1  # disorder_seed -1: the model takes the seed, 7
        assert sample["temperatures"] == [0] and sample["disorder_samples"] == 1 and "theory" not in sample
        assert _without(sample["params"], "disorder_seed") == _without(own["params"], "disorder_seed")
        assert _without(sample, "params", "temperatures", "disorder_samples") == _without(
            own, "params", "temperatures", "disorder_samples", "theory"
        )
    explicit = sample_scenes(_config(disorder_samples=2, params={"L": 8, "disorder_seed": 40}))
    assert explicit["ham__disorder_2"]["params"]["disorder_seed"] == 41
    assert sample_scenes(_config()) == {}
    assert list(with_samples(config)["scenes"]) == ["ham", *samples]


@pytest.mark.parametrize(
    "scene, why",
    [
        ({"model": "pt", "temperatures": [0], "gdot": [0.01, 0.1], "seed": 1}, "no quenched disorder"),
        (HAM | {"temperatures": [0.01]}, "the scene has none"),
    ],
)
def test_a_scene_that_cannot_have_samples_is_refused_with_its_key(scene, why):
    with pytest.raises(ConfigError, match=rf"config key scenes\.x\.disorder_samples = 2: .*{why}"):
        validate({"scenes": {"x": scene | {"disorder_samples": 2}}, "figures": {}})


def test_the_spread_is_the_samples_standard_deviation_over_its_own_samples_only():
    """By hand: sigma_c 0.50, 0.52, 0.57 have mean 0.53 and sample variance (9 + 1 + 16)e-4 / 2;
    beta 1.4, 1.5, 1.9 have mean 1.6 and (0.04 + 0.01 + 0.09) / 2. A study variant, a scene
    whose name starts alike, and a collapse fit are not samples."""
    fits = pd.DataFrame(
        {
            "scene": ["ham", "ham__disorder_2", "ham__disorder_3", "ham__L_32", "ham2", "ham"],
            "fit": ["T0", "T0", "T0", "T0", "T0", "collapse"],
            "sigma_c": [0.50, 0.52, 0.57, 9.0, 9.0, 9.0],
            "beta": [1.4, 1.5, 1.9, 9.0, 9.0, 9.0],
        }
    )
    got = spread(fits, "ham")
    assert got["disorder_samples"] == 3
    assert got["sigma_c_spread"] == pytest.approx(np.sqrt(13e-4)) and got["sigma_c_sample_mean"] == pytest.approx(0.53)
    assert got["beta_spread"] == pytest.approx(np.sqrt(0.07)) and got["beta_sample_mean"] == pytest.approx(1.6)
    alone = spread(fits, "ham2")
    assert alone["disorder_samples"] == 1 and np.isnan(alone["sigma_c_spread"]) and alone["beta_sample_mean"] == 9.0


def test_the_estimate_borrows_a_samples_records_from_its_scene_only_when_it_has_none():
    config = _config(disorder_samples=3)
    records = pd.DataFrame({"scene": ["ham", "ham", "ham__disorder_3"], "wall_s": [1.0, 2.0, 5.0]})
    every, borrowed = estimate_inputs(config, records)
    assert set(every["scenes"]) == {"ham", "ham__disorder_2", "ham__disorder_3"}
    assert sorted(borrowed.loc[borrowed["scene"] == "ham__disorder_2", "wall_s"]) == [1.0, 2.0]
    assert list(borrowed.loc[borrowed["scene"] == "ham__disorder_3", "wall_s"]) == [5.0]
