"""Accuracy against the ground truth (issue 9 item 7): eta by every route, thermometry.

The trusted route (area with partial-pixel fractions) must land within 2 of the true eta with an
interval that covers it, for true eta 8 and 32, sharp and 1 mm fronts, several seeds (the sweep
is slow; one case runs by default).  The thesis's temperature route is reported as found: it reads
the background behind the nearly transparent mixed zone, and the test pins that finding.
"""

import numpy as np
import pytest


def _check_trusted(routes, true_eta):
    r = routes["area_partial"]
    assert abs(r.eta - true_eta) <= 2.0, (r.eta, true_eta)
    assert r.lo <= true_eta <= r.hi, (r.lo, r.hi, true_eta)
    assert not r.at_edge


def test_default_case_recovers_eta(default_run):
    routes = default_run[3]
    _check_trusted(routes, 8.0)
    assert abs(routes["area_labels"].eta - 8.0) <= 1.0   # sharp front: labels are enough
    assert set(routes["area_partial"].systematic) >= {"hard_labels"}


def test_temperature_route_reads_the_background(engine, default_run):
    fs, truth, seg, routes, zi, thermo = default_run
    t = routes["temperature"]
    true_T1 = engine.zones(8.0).T1_K
    # the estimates sit far above the true mixed-zone temperature, near the 400 K head ...
    assert np.all(t.mean - np.interp(t.angles_cad, engine.angles, true_T1) > 30.0)
    # ... so the thesis's route overestimates eta several-fold (as found, not a tolerance)
    assert t.eta > 3 * 8.0
    # the mixed cluster is not brighter than the gas-free background it shows
    assert np.nanmean(seg.mixed_excess) < 0.05


def test_unmixed_temperature_and_normalization(engine, default_run):
    fs, truth, seg, routes, zi, thermo = default_run
    T2 = np.interp(fs.crank_angle_cad, engine.theta, engine.T2)
    # per angle within 25 K of the model (single frames scatter with the soot pattern)
    err = (thermo.T2_K - T2).reshape(len(engine.angles), -1).mean(axis=1)
    assert np.max(np.abs(err)) < 25.0
    # N(theta) follows the ambient transmissivity the frames were rendered with
    from camless.engine.geometry import piston_position
    from camless.imaging.optics import ambient_transmissivity

    cam = engine.syn["camera"]
    tau = ambient_transmissivity(piston_position(engine.angles, engine.model.geometry),
                                 cam["gap_mm"], cam["attenuation_length_mm"])
    N = np.array([zi.N[fs.crank_angle_cad == a][0] for a in engine.angles])
    assert N == pytest.approx(tau / tau[0], rel=3e-3)


SWEEP_SEEDS = range(11, 21)


@pytest.mark.slow
@pytest.mark.parametrize("true_eta", [8.0, 32.0])
@pytest.mark.parametrize("front_mm", [0.0, 1.0])
def test_recovery_sweep(engine, true_eta, front_mm):
    """Ten seeds: every trusted estimate within 2 of the truth; the ~95 % intervals (2 standard
    errors plus the systematic variants) cover the truth in at least 9 of 10 (a 95 % interval
    that covered in every seed would be too wide or chosen after the fact)."""
    covered, worst = 0, 0.0
    for seed in SWEEP_SEEDS:
        fs, truth = engine.frames(eta=true_eta, front_mm=front_mm, seed=seed)
        seg, routes, zi, thermo = engine.chain(fs)
        r = routes["area_partial"]
        covered += r.lo <= true_eta <= r.hi
        worst = max(worst, abs(r.eta - true_eta))
        assert not r.at_edge
        print(f"eta {true_eta} front {front_mm} seed {seed}: "
              + ", ".join(f"{k} {v.eta:.2f} [{v.lo:.2f}, {v.hi:.2f}]" for k, v in routes.items()))
    print(f"eta {true_eta} front {front_mm}: max |delta eta| {worst:.2f}, covered "
          f"{covered}/{len(SWEEP_SEEDS)}")
    assert worst <= 2.0
    assert covered >= 9
