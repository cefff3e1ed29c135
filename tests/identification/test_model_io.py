"""identified.h5, the contract of the control strand: layout, monic polynomials, stable poles,
minimum-phase zeros, and a read-back that reproduces the models exactly."""

import numpy as np
import pytest
from ident_systems import harmonic_set, true_model

from camless.artifacts import ArtifactError, read_artifact, write_artifact
from camless.identification.identify import identify
from camless.identification.model_io import identified_data, read_identified


def test_identified_artifact_round_trip(tmp_path):
    hs = harmonic_set(true_model("hammerstein"), 1e-3, seed=4)
    res = identify(hs)
    path = write_artifact(tmp_path / "identified.h5", stage="identification_fit", params={},
                          **identified_data(res, hs))
    art = read_artifact(path)
    for s in ("wiener", "hammerstein"):
        num, den = art[f"{s}/numerator"], art[f"{s}/denominator"]
        n, m = art[f"{s}/order"]
        assert num.shape == (m + 1,) and den.shape == (n + 1,)
        assert num[0] == 1.0 and den[0] == 1.0
        assert np.all(art[f"{s}/poles"].real < 0) and np.all(art[f"{s}/zeros"].real < 0)
        np.testing.assert_allclose(np.sort_complex(np.roots(den)),
                                   np.sort_complex(art[f"{s}/poles"]), rtol=1e-10)
        assert art.units[f"{s}/poles"] == "rad/s"
    assert "monic" in art.attrs["normalization"]
    models = read_identified(path)
    f = np.linspace(1, 100, 7)
    for s, model in models.items():
        np.testing.assert_array_equal(model.c, res.models[s].c)
        np.testing.assert_allclose(model.gfrf(f, -f), res.models[s].gfrf(f, -f), rtol=1e-12)
    curve = art["validation/validation_rms"]
    assert curve.shape == art["validation/degree"].shape
    assert art["validation/degree"][int(art["validation/chosen"])] == n + m


def test_wrong_stage_is_rejected(tmp_path):
    path = write_artifact(tmp_path / "x.h5", stage="other", params={}, data={})
    with pytest.raises(ArtifactError, match="identification_fit"):
        read_identified(path)
