"""Synthetic IR frames of the optical engine, rendered from a two-zone simulation (sec. 2.3.2).

The stand-in for the thesis's IR camera.  Each pixel records, through the ambient air gap and the
window, eq. (2.31):

    U = tau_amb tau_win [ eps_gas E(T_gas) + (1 - eps_gas) eps_bg E(T_bg) ]      (inside the window)
    U = tau_amb eps_piston E(T_piston)                                          (outside: piston)

with E(T) the band radiance (2.29) of :mod:`camless.imaging.planck`.  The gas column over a pixel
is split by the mixture fraction f (1 = mixed zone) between

- the unmixed zone: residual gas at the model's T_2 carrying soot, dense in some places and sparse
  in others (a seeded smooth field, Fig. 2.8's red and yellow clusters);
- the mixed zone: fresh charge at the model's T_1 carrying only the soot of the transferred
  residual, diluted by the fresh charge: eps_1 = mean(eps_2) (m_t/V_1)/(m_2/V_2).

The mixed zone's extent in the window follows the model: the mean of f over the scored pixels is
V_1/V (Chosen: the projected area fraction equals the volume fraction) times a seeded
cycle-to-cycle factor (1 + sigma xi); its shape is a seeded smooth random field, biased towards
the intake side and evolving slowly with crank angle, cut at the level that gives that fraction,
with a linear mixing front of configurable thickness.  The camera adds shot noise, row and column
(anisotropic) stripe noise, read noise, fixed hot and dead pixels and quantization.

The truth (mixture fraction, zone labels, temperatures, the gas's share of the recorded signal) is
returned apart from the frames.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from camless.imaging.optics import ViewGeometry, ambient_transmissivity
from camless.imaging.planck import Band, band_radiance

__all__ = ["CameraParams", "FrameSet", "SceneParams", "Truth", "ZoneStates", "render",
           "smooth_field", "zone_states"]

#: truth labels: 0 not scored (outside the window or excluded), 1 mixed, 2 sparse, 3 dense soot
NOT_SCORED, MIXED, SPARSE, DENSE = 0, 1, 2, 3


@dataclass(frozen=True)
class SceneParams:
    """What is in the cylinder besides the gas state (all Chosen; see config.yaml).

    Temperatures [K] of head, valves, spark plug and piston; grey emissivities of the sooted
    background and the piston; window transmissivity; soot emissivities of the unmixed zone and the
    fraction of it that is dense; lengths [mm] of the random structure, the soot transition and
    the mixing front; the intake-side bias of the mixed zone (in units of the field's standard
    deviation across the window radius); the cycle-to-cycle relative scatter of the mixed-zone
    area; the crank-angle period [CAD] over which the structure turns over.
    """

    T_head_K: float = 400.0
    T_intake_valve_K: float = 400.0
    T_exhaust_valve_K: float = 450.0
    T_spark_K: float = 750.0
    T_piston_K: float = 400.0
    eps_background: float = 0.95
    eps_piston: float = 0.9
    tau_window: float = 0.88
    eps_dense: float = 0.5
    eps_sparse: float = 0.2
    dense_fraction: float = 0.4
    soot_transition_mm: float = 1.5
    structure_length_mm: float = 6.0
    intake_bias: float = 1.0
    front_mm: float = 0.0
    cycle_scatter_rel: float = 0.03
    turnover_cad: float = 200.0


@dataclass(frozen=True)
class CameraParams:
    """IR camera: band, exposure scaling, noise (all Chosen; see config.yaml).

    ``saturation_T_K``: a blackbody at this temperature (seen without window and air) fills the
    full scale 2**bits - 1.  ``full_well_e``: electrons at full scale (shot noise).  Stripe and
    read noise standard deviations in counts; hot (saturated) and dead (zero) pixel fractions,
    fixed for the camera.  Air gap and attenuation length of the ambient path [mm].
    """

    band: Band = Band()
    saturation_T_K: float = 800.0
    bits: int = 14
    full_well_e: float = 2.0e5
    read_noise_counts: float = 2.0
    row_noise_counts: float = 1.5
    col_noise_counts: float = 0.5
    hot_pixel_fraction: float = 5e-4
    dead_pixel_fraction: float = 5e-4
    gap_mm: float = 20.0
    attenuation_length_mm: float = 400.0

    @property
    def full_scale(self) -> int:
        return 2**self.bits - 1


@dataclass(frozen=True)
class ZoneStates:
    """Two-zone model state at the imaged crank angles (one entry per angle).

    Attributes
    ----------
    theta_cad : ndarray
    V1_fraction : ndarray
        V_1/V of the model.
    T1_K, T2_K : ndarray
        Zone temperatures (T_1 nan while the mixed zone is empty).
    soot_ratio : ndarray
        (m_t/V_1)/(m_2/V_2): soot concentration of the mixed zone relative to the unmixed.
    piston_position_m : ndarray
        s(theta), eq. (2.1).
    """

    theta_cad: np.ndarray
    V1_fraction: np.ndarray
    T1_K: np.ndarray
    T2_K: np.ndarray
    soot_ratio: np.ndarray
    piston_position_m: np.ndarray


@dataclass(frozen=True)
class FrameSet:
    """What the processing reads: frames and their metadata, nothing of the truth.

    frames (n, H, W) uint16 counts; crank_angle_cad, cycle (n,); window and exclusion masks
    (H, W) bool; background frames without gas emission (m, H, W) and their angles (m,), or
    empty arrays when there are none.
    """

    frames: np.ndarray
    crank_angle_cad: np.ndarray
    cycle: np.ndarray
    window_mask: np.ndarray
    exclusion_mask: np.ndarray
    background: np.ndarray
    background_crank_angle_cad: np.ndarray


@dataclass(frozen=True)
class Truth:
    """Ground truth of a :class:`FrameSet`, stored apart (the processing never reads it).

    mixture_fraction (n, H, W); labels (n, H, W) int8 (0 not scored, 1 mixed, 2 sparse, 3 dense);
    area_fraction (n,) mean f over the scored pixels; V1_fraction, T1_K, T2_K (n,) of the model;
    gas_share (n,) the mixed zone's own emission as a fraction of what its pixels record;
    eps_mixed (n,) the mixed zone's soot emissivity.
    """

    mixture_fraction: np.ndarray
    labels: np.ndarray
    area_fraction: np.ndarray
    V1_fraction: np.ndarray
    T1_K: np.ndarray
    T2_K: np.ndarray
    gas_share: np.ndarray
    eps_mixed: np.ndarray


@functools.lru_cache(maxsize=8)
def _gaussian_filter(h: int, w: int, length_px: float) -> np.ndarray:
    ky = np.fft.fftfreq(h)[:, None]
    kx = np.fft.rfftfreq(w)[None, :]
    return np.exp(-2.0 * (np.pi * length_px) ** 2 * (kx**2 + ky**2))


def smooth_field(rng: np.random.Generator, shape: tuple[int, int], length_px: float) -> np.ndarray:
    """Seeded Gaussian random field with correlation length ``length_px``, unit variance."""
    h, w = shape
    noise = rng.standard_normal((h, w))
    g = np.fft.irfft2(np.fft.rfft2(noise) * _gaussian_filter(h, w, float(length_px)), s=(h, w))
    return (g - g.mean()) / g.std()


def _front(psi: np.ndarray, grad: np.ndarray, level: float, width_px: float) -> np.ndarray:
    if width_px <= 0:
        return (psi < level).astype(float)
    return np.clip(0.5 + (level - psi) / (width_px * grad), 0.0, 1.0)


def _level_for_fraction(psi, grad, width_px, target) -> float:
    """The cut level at which the mean of the front profile equals ``target`` (bisection)."""
    if width_px <= 0:
        return float(np.quantile(psi, target)) if target > 0 else -np.inf
    lo, hi = float(psi.min()) - 1.0, float(psi.max()) + 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _front(psi, grad, mid, width_px).mean() < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _gradient(field: np.ndarray) -> np.ndarray:
    gy, gx = np.gradient(field)
    return np.maximum(np.hypot(gx, gy), 1e-6)


def _camera(U: np.ndarray, cam: CameraParams, u_sat: float, rng: np.random.Generator,
            hot: np.ndarray, dead: np.ndarray) -> np.ndarray:
    fs = cam.full_scale
    counts = U / u_sat * fs
    e_per_count = cam.full_well_e / fs
    # shot and read noise are independent Gaussians: one draw with the summed variance
    sigma = np.sqrt(np.maximum(counts, 0.0) / e_per_count + cam.read_noise_counts**2)
    h, w = U.shape
    noisy = (counts + sigma * rng.standard_normal((h, w))
             + cam.row_noise_counts * rng.standard_normal((h, 1))
             + cam.col_noise_counts * rng.standard_normal((1, w)))
    noisy[hot] = fs
    noisy[dead] = 0.0
    return np.clip(np.rint(noisy), 0, fs).astype(np.uint16)


def render(view: ViewGeometry, scene: SceneParams, camera: CameraParams, zones: ZoneStates,
           n_cycles: int, n_background_cycles: int, seed: int) -> tuple[FrameSet, Truth]:
    """Render ``n_cycles`` cycles at every angle of ``zones`` and gas-free background frames.

    Frames are ordered cycle-major within angle: index = angle_index * n_cycles + cycle.
    Deterministic for a given ``seed``.
    """
    rng = np.random.default_rng(seed)
    h, w = view.height_px, view.width_px
    x, y = view.coordinates()
    window = view.window_mask()
    excl = view.exclusion_mask() & window
    scored = window & ~excl
    part = view.part_map()
    band = camera.band
    temps = np.array([scene.T_piston_K, scene.T_head_K, scene.T_intake_valve_K,
                      scene.T_exhaust_valve_K, scene.T_spark_K])
    eps = np.array([scene.eps_piston] + [scene.eps_background] * 4)
    bg = (eps * band_radiance(temps, band))[part]          # emission behind the gas / piston
    u_sat = float(band_radiance(camera.saturation_T_K, band))
    n_px = h * w
    hot = np.zeros(n_px, bool)
    dead = np.zeros(n_px, bool)
    pick = rng.permutation(n_px)
    n_hot, n_dead = int(camera.hot_pixel_fraction * n_px), int(camera.dead_pixel_fraction * n_px)
    hot[pick[:n_hot]] = True
    dead[pick[n_hot:n_hot + n_dead]] = True
    hot, dead = hot.reshape(h, w), dead.reshape(h, w)
    tau_amb = ambient_transmissivity(zones.piston_position_m, camera.gap_mm,
                                     camera.attenuation_length_mm)
    L_px = scene.structure_length_mm / view.pixel_mm
    front_px = scene.front_mm / view.pixel_mm
    trans_px = scene.soot_transition_mm / view.pixel_mm
    r_win = view.window_diameter_mm / 2.0
    eps_mean = scene.eps_sparse + (scene.eps_dense - scene.eps_sparse) * scene.dense_fraction
    n_ang = zones.theta_cad.size
    n = n_ang * n_cycles
    frames = np.zeros((n, h, w), np.uint16)
    f_all = np.zeros((n, h, w), np.float16)
    labels = np.zeros((n, h, w), np.int8)
    area = np.zeros(n)
    share = np.full(n, np.nan)
    eps1_all = np.zeros(n)
    theta = np.repeat(zones.theta_cad, n_cycles)
    cycle = np.tile(np.arange(n_cycles), n_ang)
    # one pair of structure fields per cycle, turned over slowly with crank angle
    cyc_fields = [(smooth_field(rng, (h, w), L_px), smooth_field(rng, (h, w), L_px))
                  for _ in range(n_cycles)]
    scatter = 1.0 + scene.cycle_scatter_rel * rng.standard_normal((n_ang, n_cycles))
    u_T2 = band_radiance(zones.T2_K, band)
    u_T1 = band_radiance(np.nan_to_num(zones.T1_K, nan=zones.T2_K), band)
    for a in range(n_ang):
        phase = 2.0 * np.pi * zones.theta_cad[a] / scene.turnover_cad
        eps1 = float(np.clip(eps_mean * np.nan_to_num(zones.soot_ratio[a]), 0.0, 1.0))
        for c in range(n_cycles):
            k = a * n_cycles + c
            g1, g2 = cyc_fields[c]
            psi = np.cos(phase) * g1 + np.sin(phase) * g2 - scene.intake_bias * y / r_win
            target = float(np.clip(zones.V1_fraction[a] * scatter[a, c], 0.0, 0.98))
            grad = _gradient(psi) if front_px > 0 else psi
            level = _level_for_fraction(psi[scored], grad[scored], front_px, target)
            f = _front(psi, grad, level, front_px) if target > 0 else np.zeros((h, w))
            f[~window] = 0.0
            soot = smooth_field(rng, (h, w), L_px)
            t_soot = np.quantile(soot[scored], 1.0 - scene.dense_fraction)
            dense_w = _front(-soot, _gradient(soot), -t_soot, trans_px)
            eps2 = scene.eps_sparse + (scene.eps_dense - scene.eps_sparse) * dense_w
            gas1 = eps1 * u_T1[a]
            mixed = gas1 + (1.0 - eps1) * bg
            unmixed = eps2 * u_T2[a] + (1.0 - eps2) * bg
            U = np.where(window, scene.tau_window * (f * mixed + (1.0 - f) * unmixed), bg)
            U = tau_amb[a] * U
            frames[k] = _camera(U, camera, u_sat, rng, hot, dead)
            f_all[k] = f
            lab = np.where(f >= 0.5, MIXED, np.where(dense_w >= 0.5, DENSE, SPARSE))
            labels[k] = np.where(scored, lab, NOT_SCORED)
            area[k] = f[scored].mean()
            eps1_all[k] = eps1
            if target > 0:
                m = scored & (f >= 0.5)
                share[k] = float(np.mean(gas1 / mixed[m]))
    bg_theta = np.repeat(zones.theta_cad, n_background_cycles)
    background = np.zeros((bg_theta.size, h, w), np.uint16)
    for k, th in enumerate(bg_theta):
        a = int(np.flatnonzero(zones.theta_cad == th)[0])
        U = tau_amb[a] * np.where(window, scene.tau_window * bg, bg)
        background[k] = _camera(U, camera, u_sat, rng, hot, dead)
    fs = FrameSet(frames, theta.astype(float), cycle.astype(np.int64), window, excl,
                  background, bg_theta.astype(float))
    idx = np.repeat(np.arange(n_ang), n_cycles)
    truth = Truth(f_all, labels, area, zones.V1_fraction[idx], zones.T1_K[idx], zones.T2_K[idx],
                  share, eps1_all)
    return fs, truth


def zone_states(result, angles_cad, geometry) -> ZoneStates:
    """:class:`ZoneStates` of a :class:`camless.engine.twozone.TwoZoneResult` at grid angles.

    ``geometry`` is the engine's :class:`camless.engine.geometry.EngineGeometry` (for s(theta),
    eq. (2.1)).
    """
    from camless.engine.geometry import piston_position

    ang = np.asarray(angles_cad, dtype=float)
    get = {k: np.array([result.at(k, a) for a in ang]) for k in
           ("V1_m3", "V2_m3", "V_cyl_m3", "T1_K", "T2_K", "mt_kg", "m2_kg")}
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(get["V1_m3"] > 0,
                         (get["mt_kg"] / get["V1_m3"]) / (get["m2_kg"] / get["V2_m3"]), 0.0)
    v1 = get["V1_m3"] / get["V_cyl_m3"]
    t1 = np.where(v1 > 1e-6, get["T1_K"], np.nan)
    return ZoneStates(ang, np.where(v1 > 1e-6, v1, 0.0), t1, get["T2_K"], ratio,
                      np.asarray(piston_position(ang, geometry), dtype=float))
