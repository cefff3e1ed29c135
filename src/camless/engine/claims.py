"""Claim values for the thesis's chapter-2 conclusions, computed from simulation summaries.

Each function takes plain numbers (or arrays) and returns :class:`ClaimValue` objects: the
thesis's statement, the quantity we measure, its value, and whether the statement holds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.engine.twozone import ONSET_MASS_FRACTION, mixed_zone_onset_cad

__all__ = [
    "ClaimValue",
    "asynchronous_intake_claim",
    "eta_monotone_claim",
    "eta_proportional_claim",
    "exhaust_retard_claims",
    "eta_unmixed_temperature_claim",
    "intake_retard_claim",
    "PROPORTIONALITY_TOLERANCE",
    "mixed_zone_onset_claim",
    "study_claims",
]


@dataclass(frozen=True)
class ClaimValue:
    """One claim row.

    Attributes
    ----------
    claim_id : str
        Stable identifier.
    statement : str
        What the thesis says (section / figure).
    quantity : str
        What we measure.
    value : float
        Our value.
    unit : str
    thesis_value : str
        The thesis's number or qualitative statement.
    holds : bool
        Whether our value supports the statement.
    """

    claim_id: str
    statement: str
    quantity: str
    value: float
    unit: str
    thesis_value: str
    holds: bool


def intake_retard_claim(mix_nominal: float, mix_retard: float) -> ClaimValue:
    """Section 2.4.1 / Fig. 2.12: a 10 CAD intake retard promotes mixing."""
    ratio = mix_retard / mix_nominal
    return ClaimValue("intake_retard_promotes_mixing",
                      "10 CAD retard of intake valve timing promotes mixing "
                      "(sec. 2.4.1, Fig. 2.12)",
                      "mixing degree retard / nominal", float(ratio), "1", "> 1", bool(ratio > 1))


def exhaust_retard_claims(mix_nominal: float, mix_retard: float, m2_ivo_nominal: float,
                          m2_ivo_retard: float, T2_ivo_nominal: float,
                          T2_ivo_retard: float) -> list[ClaimValue]:
    """Section 2.4.2 / Fig. 2.13: exhaust retard enhances mixing but reduces the residual's mass
    and temperature at IVO."""
    r_mix = mix_retard / mix_nominal
    r_m = m2_ivo_retard / m2_ivo_nominal
    d_T = T2_ivo_retard - T2_ivo_nominal
    return [
        ClaimValue("exhaust_retard_promotes_mixing",
                   "10 CAD retard of exhaust valve timing enhances mixing (sec. 2.4.2, Fig. 2.13)",
                   "mixing degree retard / nominal", float(r_mix), "1", "> 1", bool(r_mix > 1)),
        ClaimValue("exhaust_retard_lowers_residual_mass",
                   "exhaust retard reduces the retained residual mass at IVO (sec. 2.4.2)",
                   "m_2(IVO) retard / nominal", float(r_m), "1", "< 1", bool(r_m < 1)),
        ClaimValue("exhaust_retard_lowers_residual_temperature",
                   "exhaust retard reduces the retained residual temperature at IVO (sec. 2.4.2)",
                   "T_2(IVO) retard - nominal", float(d_T), "K", "< 0", bool(d_T < 0)),
    ]


def asynchronous_intake_claim(m2_ivc_sync: float, m2_ivc_async: float) -> ClaimValue:
    """Section 2.4.3 / Fig. 2.14: asynchronous intake mixes better -- less unmixed mass at IVC."""
    r = m2_ivc_async / m2_ivc_sync
    return ClaimValue("asynchronous_intake_mixes_better",
                      "asynchronous intake valves give better mixing, i.e. less unmixed-zone mass "
                      "at IVC (sec. 2.4.3, Fig. 2.14)",
                      "m_2(IVC) asynchronous / synchronous", float(r), "1", "< 1", bool(r < 1))


def eta_monotone_claim(etas, mixing) -> ClaimValue:
    """Fig. 2.6: the mixing degree grows with eta while the unmixed-zone temperature does not
    depend on it; here the monotonicity, with the slope as value."""
    etas = np.asarray(etas, dtype=float)
    mixing = np.asarray(mixing, dtype=float)
    order = np.argsort(etas)
    mono = bool(np.all(np.diff(mixing[order]) > 0))
    slope = float(etas @ mixing / (etas @ etas))
    return ClaimValue("mixing_degree_rises_with_eta",
                      "the mixing degree m_t(IVC)/m_2(IVO) rises with eta (Fig. 2.6)",
                      "slope d(mixing degree)/d(eta)", slope, "1", "monotone", mono)


#: Largest relative deviation of the mixing degree from proportionality in eta that still counts
#: as "exactly proportional": the only departures the equations allow are the unmixed-zone
#: floor m_2/(m_2 + floor) of the transfer (floor 1e-6 of the initial mass, so ~1e-5 of the
#: transfer while m_2 is a tenth of it) and the integration tolerance (rtol 1e-8).
PROPORTIONALITY_TOLERANCE = 1e-4


def eta_proportional_claim(etas, mixing) -> ClaimValue:
    """Fig. 2.6 / (2.24): the mixing degree is proportional to eta -- a structural property.

    The intake flows m_v and velocities v_v of (2.24) come from the cylinder volume system
    (2.5)-(2.12), which does not depend on the zone split, and T_2 does not depend on eta
    (transferred mass leaves the unmixed zone at its own specific enthalpy, and (2.23) gives
    it heat in proportion to its mass); m_2(IVO) precedes any transfer.  So dm_t/dt = eta f(t)
    with f independent of eta and m_t(IVC)/m_2(IVO) = eta x const: an eta sweep carries one
    number, its slope, and what distinguishes the etas for an eta calibration is the mixed
    zone's temperature.  Value: max over eta > 0 of |mixing / (s eta) - 1|, s the
    least-squares slope through the origin; holds when it is below
    :data:`PROPORTIONALITY_TOLERANCE` and eta = 0 gives no mixing.
    """
    etas = np.asarray(etas, dtype=float)
    mixing = np.asarray(mixing, dtype=float)
    pos = etas > 0
    if pos.sum() < 2:
        raise ValueError("proportionality needs at least two positive etas")
    slope = float(etas @ mixing / (etas @ etas))
    dev = float(np.max(np.abs(mixing[pos] / (slope * etas[pos]) - 1.0)))
    zero_ok = bool(np.all(mixing[~pos] == 0.0))
    return ClaimValue("mixing_degree_proportional_to_eta",
                      "the mixing degree m_t(IVC)/m_2(IVO) is proportional to eta "
                      "(structural, from (2.24) and Fig. 2.6)",
                      "max relative deviation of the mixing degree from slope x eta", dev, "1",
                      f"< {PROPORTIONALITY_TOLERANCE:g}",
                      bool(dev < PROPORTIONALITY_TOLERANCE and zero_ok))


def eta_unmixed_temperature_claim(T2_traces: np.ndarray) -> ClaimValue:
    """Fig. 2.6: the mixing degree does not affect the unmixed-zone temperature.

    ``T2_traces`` has one row per eta (finite where the unmixed zone exists)."""
    T2 = np.asarray(T2_traces, dtype=float)
    spread = float(np.nanmax(np.nanmax(T2, axis=0) - np.nanmin(T2, axis=0)))
    return ClaimValue("eta_leaves_unmixed_temperature",
                      "the mixing degree does not affect the unmixed-zone temperature (Fig. 2.6)",
                      "max spread of T_2 over eta", spread, "K", "~0", bool(spread < 1.0))


def mixed_zone_onset_claim(theta_cad, m1_kg, m_cyl_kg, ivo_cad: float,
                           fraction: float = ONSET_MASS_FRACTION) -> ClaimValue:
    """Section 2.3.1: "the mixed zone is generated after 40 CAD because of a back flow in the
    beginning of IVO" (Fig. 2.6); the IR image at 40 CAD shows no mixed zone yet, those from
    50 CAD do (Fig. 2.8).

    Value: first angle after IVO where the mixed zone holds ``fraction`` of the cylinder mass.
    ``holds`` only says that the zone appears at all; the verdict compares the angle with the
    thesis's interval in ``thesis_claims.csv``.
    """
    onset = mixed_zone_onset_cad(theta_cad, m1_kg, m_cyl_kg, ivo_cad, fraction)
    return ClaimValue("mixed_zone_onset", "the mixed zone appears only after 40 CAD, because "
                      "of back-flow right after IVO (sec. 2.3.1, Fig. 2.6; Fig. 2.8)",
                      f"first angle with m_1 >= {fraction:g} m_cyl", onset, "CAD", "40..50",
                      bool(np.isfinite(onset)))


def study_claims(labels, mixing_degree, m2_ivo_kg, T2_ivo_K, m2_ivc_kg) -> list[ClaimValue]:
    """The five valve-timing conclusions of sec. 2.4 from per-case summary arrays.

    Parameters
    ----------
    labels : sequence of str
        Case labels ``"<study>/<case>"``; needs ``intake_timing/{nominal,retard}``,
        ``exhaust_timing/{nominal,retard}`` and ``intake_sync/{synchronous,asynchronous}``.
    mixing_degree, m2_ivo_kg, T2_ivo_K, m2_ivc_kg : array_like
        Per-case values aligned with ``labels``.
    """
    idx = {lab: i for i, lab in enumerate(labels)}

    def get(arr, lab):
        return float(np.asarray(arr, dtype=float)[idx[lab]])

    out = [intake_retard_claim(get(mixing_degree, "intake_timing/nominal"),
                               get(mixing_degree, "intake_timing/retard"))]
    out += exhaust_retard_claims(get(mixing_degree, "exhaust_timing/nominal"),
                                 get(mixing_degree, "exhaust_timing/retard"),
                                 get(m2_ivo_kg, "exhaust_timing/nominal"),
                                 get(m2_ivo_kg, "exhaust_timing/retard"),
                                 get(T2_ivo_K, "exhaust_timing/nominal"),
                                 get(T2_ivo_K, "exhaust_timing/retard"))
    out.append(asynchronous_intake_claim(get(m2_ivc_kg, "intake_sync/synchronous"),
                                         get(m2_ivc_kg, "intake_sync/asynchronous")))
    return out
