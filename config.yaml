# camless: configuration of the full reproduction.
#
# Every science setting lives here, with its unit in the key name and the thesis section, table
# or figure it comes from.  Settings the thesis leaves open say "chosen" and why.  The smoke
# workflow (config/smoke.yaml) overrides sizes only.  The schema is workflow/schemas/.

actuator:
  # Table 3.1 (section 3.3.2): physical parameters, SI units, transcribed in data/.
  table: data/actuator/table_3_1.csv
  inner_loop:
    # i = k_st (r - x_p), Fig. 3.4.  The thesis does not give k_st.  Chosen: 100 A/m puts the
    # peak of |H1| at 24.99 Hz with x_peq = 2 mm, matching "the resonance ... near 25 Hz"
    # (Fig. 3.5a).  The resonance scales with k_st times the orifice gain a34 (DESIGN.md).
    k_st_A_per_m: 100.0
    # Equilibrium piston position x_peq (section 3.3.1, "Variable shift").  Not given.
    # Chosen: 2 mm, mid-stroke of the 0..4 mm valve lifts of chapter 4; gives
    # p_ceq = (k_p x_peq + F_pre)/A_c = 2.60 MPa, so both orifice drops p_s - p_ceq and
    # p_ceq - p_r stay positive (feasible range 0 < x_peq < 3.98 mm for Table 3.1).
    x_peq_mm: 2.0
  h1:
    # Frequency axis of Fig. 3.5a and of the spectra of Figs. 3.6-3.7: 1..100 Hz.
    f_min_Hz: 1.0
    f_max_Hz: 100.0
    # Size: grid points on [f_min_Hz, f_max_Hz] (0.01 Hz spacing).
    n_frequencies: 9901
