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
    # (Fig. 3.5a).  The resonance scales with k_st times the orifice gain a34 (docs/design.md).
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

engine:
  # Thesis chapter 2 (sections 2.2-2.4).  Geometry (bore, rod, displacement, compression ratio)
  # is read from Table 2.1, transcribed with units and source in data/engine/table_2_1.csv.
  table: data/engine/table_2_1.csv
  # Section 2.3.1: "The engine runs at steady speed of 1500 RPM".
  speed_rpm: 1500.0
  manifold:
    # Table 2.1: intake 0.55 bar / 300 K, exhaust 0.85 bar / 800 K, wall 400 K.
    p_im_Pa: 55000.0
    T_im_K: 300.0
    p_em_Pa: 85000.0
    T_em_K: 800.0
    T_wall_K: 400.0
  gas:
    # Section 2.2.1: ideal gas with constant R and gamma (the thesis gives neither).
    # Chosen: R of air; gamma = 1.35, between fresh air at 300 K (1.40) and residual near
    # 900 K (1.33), the mean over the gas-exchange temperatures of the Cantera reference.
    R_J_per_kgK: 287.0
    gamma: 1.35
  woschni:
    # (2.9) h = alpha L^-0.2 p^0.8 T^-0.55 w^0.8.  alpha: thesis value 2.00 (sec. 2.3.1); the
    # pipeline re-fits it (engine_calibration) and the later stages use the fitted value.
    alpha: 2.0
    # Chosen: characteristic velocity w = 6.18 x mean piston speed, Woschni's gas-exchange
    # coefficient (Woschni 1967; Heywood, Internal Combustion Engine Fundamentals, eq. 12.19).
    velocity_coefficient: 6.18
    # Chosen: p in kPa in (2.9), the unit of Woschni's correlation (Heywood eq. 12.19); with
    # alpha = 2 this gives h of order 30-300 W/(m^2 K) during gas exchange.
    pressure_unit_Pa: 1000.0
  flow:
    # (2.10)-(2.11): thesis C_d = 0.85 (sec. 2.3.1); re-fitted by engine_calibration.
    Cd: 0.85
    # Chosen: Phi of (2.12) is continued linearly to 0 above this pressure ratio; removes the
    # infinite slope at r_p -> 1 (non-Lipschitz ODE at zero pressure difference).  The largest
    # change of the flow is 0.52 % of the choked flow (at r_p = 0.99998; it scales as
    # sqrt(1 - r_lin): 3.7 % at 0.995); the mixing degree moves by 0.1 % from 0.995 to 0.9999.
    linear_pressure_ratio: 0.9999
  initial:
    # Section 2.4.1: simulations start from the same state at -200 CAD; the state is not given.
    theta_cad: -200.0
    # Chosen: late expansion of a stoichiometric SI part-load cycle: 2.0 bar, 1100 K give a
    # trapped mass (0.345 g) equal to fresh charge plus residual of the nominal cycle
    # (0.31 g) within 10 %, and a residual near 690 K at IVO.
    p_Pa: 200000.0
    T_K: 1100.0
  # Chosen: 720 CAD window (-200 .. 520 CAD), one full cycle; after IVC the cylinder is closed.
  theta_end_cad: 520.0
  # Size: output grid spacing [CAD] (valve events are always on the grid).
  output_step_cad: 1.0
  twozone:
    # eta of (2.24) for the valve-timing studies: the thesis's optical-engine value (sec. 2.3.2,
    # "best tuned eta of 8").  The imaging strand re-estimates it.
    eta: 8.0
    # Where the valve-timing studies (engine_study, engine_sensitivity) take eta from: "fixed"
    # (eta above) or "imaging" (the trusted route of results/imaging/eta_calibration.h5, so the
    # DAG runs frames -> eta -> studies).  Chosen: fixed, the thesis's value.
    eta_source: fixed
    # Chosen: the transfer (2.24) is scaled by m2/(m2 + floor), floor = 1e-6 x initial mass, so
    # the unmixed zone empties smoothly (docs/design.md); no effect while m2 >> floor.
    unmixed_mass_floor_rel: 1.0e-6
    # Chosen: exhaust back-flow joins the unmixed (residual) zone; (2.15) as printed puts it in
    # the mixed zone, which would create a mixed zone before IVO, contrary to sec. 2.3.1.
    ev_inflow_zone: unmixed
  valves:
    # Timing from sec. 2.3.1: EVO -168, EVC -20, IVO 32, IVC 180 CAD (0 = TDC of the intake
    # stroke); open_cad/close_cad are where the lift leaves/returns to zero.  Diameters from
    # Table 2.1.  Chosen (the thesis gives no lift curve): 8 mm plateau and 30 CAD
    # raised-cosine ramps (3.3 ms at 1500 rpm, the transition time of electrohydraulic camless
    # actuators, ch. 3-4).  The flow area of (2.10) is the curtain pi D L up to L/D = 1/4 and
    # the port pi D^2/4 above (camless.engine.valves.flow_area): at 8 mm the 34 mm intake
    # valves (L/D = 0.235) are curtain-limited throughout, the 30 mm exhaust valves
    # (L/D = 0.267) port-limited above 7.5 mm lift.  The engine_sensitivity stage reports how
    # the conclusions depend on lift and ramp.
    intake_1: {open_cad: 32.0, close_cad: 180.0, max_lift_mm: 8.0, ramp_cad: 30.0, diameter_mm: 34.0}
    intake_2: {open_cad: 32.0, close_cad: 180.0, max_lift_mm: 8.0, ramp_cad: 30.0, diameter_mm: 34.0}
    exhaust_1: {open_cad: -168.0, close_cad: -20.0, max_lift_mm: 8.0, ramp_cad: 30.0, diameter_mm: 30.0}
    exhaust_2: {open_cad: -168.0, close_cad: -20.0, max_lift_mm: 8.0, ramp_cad: 30.0, diameter_mm: 30.0}
  solver:
    # Dormand-Prince 5(4) tolerances; mixing degree converged to < 1e-6 relative (tests).
    rtol: 1.0e-8
    atol_rel: 1.0e-10
    h_max_cad: 5.0
  reference:
    # The Cantera stand-in for GT-Power (sec. 2.3.1) runs with the thesis's C_d and alpha, so
    # that the calibration can be judged by whether it recovers them.
    Cd: 0.85
    alpha: 2.0
    rtol: 1.0e-9
    atol: 1.0e-14
  calibration:
    # Chosen: fit over the gas exchange (-200 .. 200 CAD), where the two-zone model is used;
    # compression of cold charge with one constant gamma would bias alpha.
    window_cad: [-200.0, 200.0]
    # Chosen: refit over the whole cycle and over the intake opening only; the spread of the
    # fitted values over windows is the honest uncertainty (the residuals are model error,
    # not noise, so the Gauss-Newton standard errors understate it).
    other_windows_cad: [[-200.0, 520.0], [32.0, 180.0]]
    # Start of the least-squares search, away from the answer.
    initial_Cd: 0.6
    initial_alpha: 1.0
  eta_sweep:
    # Fig. 2.6: zonal temperatures for several mixing degrees; the table feeds the imaging
    # strand's eta calibration.
    etas: [0.0, 2.0, 4.0, 8.0, 12.0, 16.0, 24.0, 32.0]
  studies:
    # Sec. 2.4.1 / Fig. 2.12: both intake valves shifted by +-10 CAD.
    intake_timing:
      cases:
        advance: {valves: [intake_1, intake_2], open_shift_cad: -10.0, close_shift_cad: -10.0}
        nominal: {valves: [], open_shift_cad: 0.0, close_shift_cad: 0.0}
        retard: {valves: [intake_1, intake_2], open_shift_cad: 10.0, close_shift_cad: 10.0}
    # Sec. 2.4.2 / Fig. 2.13: both exhaust valves shifted by +-10 CAD.
    exhaust_timing:
      cases:
        advance: {valves: [exhaust_1, exhaust_2], open_shift_cad: -10.0, close_shift_cad: -10.0}
        nominal: {valves: [], open_shift_cad: 0.0, close_shift_cad: 0.0}
        retard: {valves: [exhaust_1, exhaust_2], open_shift_cad: 10.0, close_shift_cad: 10.0}
    # Sec. 2.4.3 / Fig. 2.14: one intake valve keeps the nominal timing, the other differs.
    # Chosen (Fig. 2.14a is not given numerically): intake_2 opens 20 CAD later, closes at IVC.
    intake_sync:
      cases:
        synchronous: {valves: [], open_shift_cad: 0.0, close_shift_cad: 0.0}
        asynchronous: {valves: [intake_2], open_shift_cad: 20.0, close_shift_cad: 0.0}
  sensitivity:
    # Lift profiles the thesis does not give: every combination of n_max_lifts evenly spaced
    # maximum lifts and n_ramps evenly spaced ramp lengths, applied to all four valves.
    # Chosen ranges: 6..12 mm (L/D 0.18..0.35 intake, 0.20..0.40 exhaust: port-limited above
    # 0.25) and 15..60 CAD (1.7..6.7 ms at 1500 rpm).
    max_lift_mm_range: [6.0, 12.0]
    ramp_cad_range: [15.0, 60.0]
    # Size: grid points per axis (one DAG job per maximum lift).
    n_max_lifts: 4
    n_ramps: 4

volterra:
  # Analytic Volterra model of the actuator, thesis sections 3.2-3.3 (eqs. 3.1-3.47).  The plant
  # is the `actuator:` section's (Table 3.1, k_st = 100 A/m, x_peq = 2 mm: |H1| peaks at 25 Hz).
  #
  # Sharpness k of the tanh switch in the smooth orifice (3.30) [1/m].  Not given in the thesis.
  # Chosen: 1000 1/m.  tanh's Taylor series converges only for k |x_s| < pi/2, and the spool
  # swings ~0.71 mm at A = 1.25 mm near resonance, so k must stay below ~2200 1/m; k >= 3000
  # makes the order-4 series diverge (docs/design.md).  Within that bound a larger k is closer to
  # the original orifice (3.26); measured at 1.25 mm, N = 4: median model-vs-(tanh-)simulation
  # error of Y1 2e-5 (k=300), 4e-4 (1000), 3e-3 (2000); of Y3 1e-2, 1e-1, 4e-1.  1000 is the
  # largest value that keeps every harmonic up to 4 within ~12 % (median).
  k_tanh_per_m: 1000.0
  # Truncation order N of (3.37) and of the Volterra series; the thesis computes "up to the
  # fourth order" (sec. 3.3.2) and Fig. 3.6 shows harmonics 0..4.  The GFRFs of Fig. 3.5 use
  # it; the spectra start at it and go up to spectra.max_order per tone.
  order: 4
  gfrf:
    # Figs. 3.5b/c: H2 and an H3 slice on [-100, 100] Hz per axis (1 Hz spacing).
    grid_f_max_Hz: 100.0
    n_grid: 201
    # Fig. 3.5c slice: f3 at the resonance (the thesis's peaks are near (25, -25, 25) Hz).
    h3_f3_Hz: 25.0
    # Size: random tuples per order n = 1..4 on which the literal Carleman formula (3.47)
    # checks the fast GFRFs in the run (each order-4 tuple costs ~1 s).
    n_check_tuples: 2
  spectra:
    # Sec. 3.3.2: "omega_k in {1, 2, ..., 100} in Hz" and A = 1.25 mm; Fig. 3.7 adds 0.50 and
    # 1.75 mm.  At 1.75 mm the tones near resonance cannot be summed (spool/pressure excursion
    # beyond the series' radius at 17-26 Hz, orders 5-6 not shrinking at 23-40 Hz, predicted
    # piston below its seat at 14-29 Hz): they are flagged with the reason, not reported.
    f_min_Hz: 1.0
    f_max_Hz: 100.0
    n_frequencies: 100
    amplitudes_mm: [0.50, 1.25, 1.75]
    report_amplitude_mm: 1.25
    # Truncation order per tone (issue 12 item 2): the spectra are summed to the smallest N in
    # order..max_order at which the a-posteriori error estimate of every harmonic 0..order is
    # within target_relative_error (docs/artifacts.md); a harmonic no N brings there is drawn
    # hollow with its estimate.  Chosen: max_order 16 because at 1.25 mm the slowest harmonic
    # (Y4 at 27-31 Hz, same-parity terms shrinking by ~0.6 per two orders) needs N ~ 16 to be
    # within 5 % of the smooth-orifice simulation; the Taylor expansion goes to max_order + 4
    # for the estimate.  Target 5 %: the issue's.
    max_order: 16
    target_relative_error: 0.05
    # Chosen: the order-N sum is reported only if the tail ratio (docs/artifacts.md: each order's
    # root-sum-square over its harmonics against the one two below) stays below 0.7 at every
    # n = order..N: the orders up to N + 2 are seen to shrink.  At 1.25 mm the largest ratio at
    # the orders used is 0.61 (29-31 Hz), a series that converges geometrically and whose
    # estimate bounds the simulated error; 0.7 keeps the estimate's factor 1/(1 - ratio) <= 3.3.
    max_tail_ratio: 0.7
  sweep:
    # Simulated orifices: the smooth (3.30) plant the series expands (convergence evidence)
    # and the original (3.26) the thesis simulated (Figs. 3.1, 3.6).
    orifices: [tanh, sharp]
    # Lowest RK4 step rate per orifice (integer steps per period).  Chosen: 20 kHz for the
    # smooth orifice: 20 steps per period of the lightly damped ~1 kHz hydraulic mode
    # (|h lambda| ~ 0.31, well inside RK4's stability region); halving the step changes Y1 by
    # < 1e-7.  80 kHz for the sharp orifice: its kink at x_s = 0 lowers RK4's order at every
    # crossing, and 20 kHz leaves Y1 up to 7e-6 off LSODA; 80 kHz brings it to ~1e-7
    # (tests/actuator/test_simulate.py).
    min_rate_Hz:
      tanh: 20000.0
      sharp: 80000.0
    # Chosen: successive periods agree to 1e-9 relative (the slowest mode decays at 31 1/s, so
    # the remaining transient is below ~1e-8 of the output even at 100 Hz).
    steady_tol: 1.0e-9
    min_periods: 3
    max_time_s: 30.0
    # Fig. 3.1 shows harmonics 0..5.
    n_harmonics: 5
  convergence:
    # Issue item 6, evidence that the series converges as it should: at small amplitudes the
    # order-N error of harmonic m shrinks as A^p, p the first omitted order of m's parity.
    # Chosen: amplitudes a factor 2 apart, small enough that the first omitted order dominates
    # (0.05-0.2 mm, 4-16 % of the thesis amplitude); below resonance, at it, and above it.
    amplitudes_mm: [0.05, 0.10, 0.20]
    frequencies_Hz: [10.0, 25.0, 60.0]
    # Chosen: errors down to ~4e-14 mm must be resolved (order 4 at 60 Hz, 0.05 mm); RK4 at
    # 40 kHz bends the 60 Hz slopes by 0.23, at 160 kHz by < 0.002, so 160 kHz, with
    # successive periods equal to 1e-12.
    min_rate_Hz: 160000.0
    steady_tol: 1.0e-12
    # Chosen: the stage fails if any slope is further than this from its predicted power.
    max_slope_deviation: 0.05

imaging:
  # Chapter 2 imaging, sec. 2.3.2, eqs. (2.29)-(2.32), Figs. 2.8-2.11: IR frames -> median
  # filter + K-means (2.30) -> N(theta), in-situ Planck fit (2.32) -> eta by two routes.
  # Where the frames come from: "synthetic" (rendered from the two-zone model at a known true
  # eta; the truth is stored apart) or "user" (your frames, imaging.user; README).
  source: synthetic
  user:
    # An HDF5 stack (.h5) or a CSV manifest (.csv: file,crank_angle_cad,cycle per row, image
    # paths relative to the manifest); README "Bring your own frames" gives the format.
    path: ""
    # CSV manifest only: mask images (nonzero = inside the window / excluded).
    window_mask: ""
    exclusion_mask: ""
  synthetic:
    seed: 20
    # True eta of the rendered engine.  Chosen: the thesis's calibrated value (sec. 2.3.2).
    true_eta: 8.0
    # Sec. 2.3.2: "At 30, 40, 50, 60, and 70 CAD, images are taken ten times in consecutive
    # cycles".
    angles_cad: [30.0, 40.0, 50.0, 60.0, 70.0]
    n_cycles: 10
    # Chosen: gas-free frames (motored cycles) per angle for the area route's background map.
    n_background_cycles: 2
    # Size: 320 x 240 pixels (the speed target's frame); 0.3 mm per pixel fits the 58 mm window
    # (193 px) with a piston margin.
    width_px: 320
    height_px: 240
    pixel_mm: 0.3
    layout:
      # Chosen (the thesis shows the arcs, Fig. 2.8, not their positions): a four-valve head
      # with the valves of Table 2.1 (34 / 30 mm) inside the 86 mm bore, intake on top,
      # exhaust below, central spark plug (M14: 7 mm radius, 9 mm excluded, sec. 2.3.2).
      intake_centers_mm: [[-19.0, 17.0], [19.0, 17.0]]
      exhaust_centers_mm: [[-16.0, -19.0], [16.0, -19.0]]
      spark_center_mm: [0.0, 0.0]
      spark_radius_mm: 7.0
      exclusion_radius_mm: 9.0
    scene:
      # Background parts (sec. 2.3.2: "controlled at relatively lower temperature by the
      # engine coolant"): head and intake valves at the wall temperature of Table 2.1; exhaust
      # valves Chosen 50 K hotter; the spark plug hot (Chosen 750 K: "excessively high image
      # output around the spark plug"); piston at the wall temperature (sec. 2.3.2).
      T_head_K: 400.0
      T_intake_valve_K: 400.0
      T_exhaust_valve_K: 450.0
      T_spark_K: 750.0
      T_piston_K: 400.0
      # Sec. 2.3.2: background "soot emissivity ... very high (~1)"; Chosen 0.95; piston
      # crown 0.9; sapphire window 0.88 in 3-5 um.
      eps_background: 0.95
      eps_piston: 0.9
      tau_window: 0.88
      # Unmixed-zone soot: 0.5 dense ("constant soot emissivity of 0.5", sec. 2.3.2, [61]),
      # Chosen 0.2 sparse over 60 % of the zone (Fig. 2.8 shows both), 1.5 mm transition.
      eps_dense: 0.5
      eps_sparse: 0.2
      dense_fraction: 0.4
      soot_transition_mm: 1.5
      # Chosen: 6 mm correlation length of the chaotic structure, a bias of one standard
      # deviation towards the intake side (the charge enters there), turned over in 200 CAD.
      structure_length_mm: 6.0
      intake_bias: 1.0
      turnover_cad: 200.0
      # Thickness of the mixing front [mm]: 0 = sharp (issue: tested at 0 and 1 mm).
      front_mm: 0.0
      # Chosen: 3 % relative cycle-to-cycle scatter of the mixed-zone area about V1/V.
      cycle_scatter_rel: 0.03
    camera:
      # Chosen: a cooled InSb mid-wave camera, 3-5 um, photon detector (kappa ~ lambda),
      # 14 bit, full scale at a 800 K blackbody, 2e5 e- full well (shot noise); stripe
      # (row/column), read noise; fixed hot/dead pixels; Beer-Lambert ambient gap (20 mm +
      # piston travel, 400 mm attenuation length: tau_amb falls ~7 % from 30 to 70 CAD).
      band_um: [3.0, 5.0]
      detector: photon
      saturation_T_K: 800.0
      bits: 14
      full_well_e: 200000.0
      read_noise_counts: 2.0
      row_noise_counts: 1.5
      col_noise_counts: 0.5
      hot_pixel_fraction: 0.0005
      dead_pixel_fraction: 0.0005
      gap_mm: 20.0
      attenuation_length_mm: 400.0
  processing:
    # Sec. 2.3.2: median filter (Chosen 5 px: removes hot/dead pixels and specks below ~1 mm).
    median_px: 5
    # beta of (2.30) (not given).  Chosen 0.99: the intensity term leads, the position term
    # (distance in window radii) keeps clusters compact without cutting the zones.
    beta: 0.99
    max_iterations: 100
    # Chosen decision "a mixed zone exists": >= 1 % of the scored pixels darker than 3 x the
    # piston (the transparent mixed zone shows the 400 K head; residual soot is >= 6 x brighter).
    mixed_max_ratio: 3.0
    mixed_min_fraction: 0.01
    piston_margin_px: 3
  calibration:
    # Sec. 2.3.2: soot emissivity 0.5, so U~_gas,1 = U~_1 / 2; Chosen 0.3 and 0.7 as the
    # systematic variants of the temperature route.
    soot_emissivity: 0.5
    soot_emissivity_range: [0.3, 0.7]
    # (2.32) fitted to two temperatures (T_2 before inflow, piston at 400 K) identifies two
    # parameters; Chosen A3 = 1 (the monochromatic Planck form).
    A3: 1.0
    T_piston_K: 400.0
    eta_step: 0.05
    # Chosen: partial-pixel mixture fractions within 3 px of the front, local levels over 7 px.
    front_band_px: 3
    level_radius_px: 7
    min_frames: 2
    # Chosen: statistical intervals of 2 standard errors (~95 %), before the systematic part.
    interval_sigma: 2.0
    # Chosen: the area route with partial-pixel fractions (docs/design.md: the mixed zone's gas
    # gives only ~0.1-1 % of its pixels' signal here, so the temperature route reads the head).
    trusted_route: area_partial
  peers:
    # Issue item 8: scikit-image SLIC superpixels then K-means of their mean intensities.
    slic_n_segments: 400
    slic_compactness: 0.05
    # Size: SLIC (~0.1 s a frame) runs on the first cycles only, every angle.
    slic_cycles: 2
identification:
  # Experimental Wiener / Hammerstein GFRFs, thesis section 3.4 (eqs. 3.48-3.78, Table 3.2).
  # The plant is the `actuator:` section's; the GFRF figures use the `volterra.gfrf` grid so that
  # Figs. 3.10-3.11 share Fig. 3.5's axes.
  records:
    # "synthetic": the measurement stand-in below (we have no prototype); "user": the records
    # in user_path (HDF5 or CSV, format in docs/artifacts.md), through the same checks.
    source: synthetic
    # Used only with source "user"; relative to the repository root.
    user_path: data/identification/example_records.csv
  # Chosen: fixed seed of the sensor noise (reproducible records).
  seed: 3411
  experiment:
    # Chosen: the original non-smooth orifice (3.26): the real spool valve has no tanh switch;
    # at the 20 kHz step below its kink leaves Y1 ~7e-6 off LSODA, far below the sensor noise.
    orifice: sharp
    # Sec. 3.3.2 / Volterra strand: omega_k in {1, ..., 100} Hz; A = 0.50, 1.25, 1.75 mm.
    f_min_Hz: 1.0
    f_max_Hz: 100.0
    n_frequencies: 100
    amplitudes_mm: [0.50, 1.25, 1.75]
    # Chosen: 2 RK4 steps per sample (20 kHz at the 10 kHz DAQ rate: 20 steps per period of
    # the ~1 kHz hydraulic mode, the Volterra sweep's rate).
    substeps: 2
    # Chosen: the transient discarded is the longer of 0.3 s and 2 periods (the slowest mode
    # decays at 31 1/s: e^-9 of the initial nonlinear mismatch is left, far below the noise).
    settle_min_s: 0.3
    settle_periods: 2.0
    # Chosen: 4 whole periods per tone (3 or more give a period-to-period noise estimate).
    n_record_periods: 4
    # Chosen: the sensor is zeroed on a 0.5 s record at rest (u = 0).
    rest_record_s: 0.5
    # Not in the thesis (no friction data).  Chosen: piston seal Coulomb friction 1.5 N (~1 %
    # of the ~115 N pressure force at p_ceq) plus 2 N s/m viscous (27 % of Table 3.1's b_p);
    # spool 0.05 N (~4 % of its spring force at 0.5 mm) plus 1 N s/m (7 % of b_s).  Smoothing
    # velocity 5 mm/s (~5 % of the spool's and 2 % of the piston's peak velocity near
    # resonance); slopes at rest F_c/(m v_c) <= 400 1/s, far inside RK4's stability region.
    piston_friction:
      coulomb_N: 1.5
      viscous_N_s_per_m: 2.0
      velocity_scale_m_per_s: 0.005
    spool_friction:
      coulomb_N: 0.05
      viscous_N_s_per_m: 1.0
      velocity_scale_m_per_s: 0.005
    # Chosen: internal leakage across the piston C_l = 5e-14 m^3/(s Pa) (7.5 mL/min at the
    # equilibrium pressure drop, ~2 % of the orifice flow at 0.5 mm spool opening).
    leakage_m3_per_s_Pa: 5.0e-14
    # Chosen: relative errors of Table 3.1 entries in the "true" plant: bulk modulus -20 %
    # (entrained air and hose compliance lower the effective value), discharge coefficient
    # +10 % (sharp-edged spool orifices: 0.6-0.7), control volume +10 % (line dead volume).
    parameter_errors:
      beta: -0.2
      C_d: 0.1
      V_co: 0.1
    sensor:
      # Table 3.2 gives the parts, not their figures.  Chosen: 1 um RMS position noise
      # (Microstrain NC-DVRT class resolution), a 16-bit ADC (PCI-DAS1602-16) over a 0..10 mm
      # span (covers the piston travel around x_peq = 2 mm), 10 kHz real-time rate (xPC target).
      noise_std_um: 1.0
      adc_bits: 16
      range_mm: 10.0
      sample_rate_Hz: 10000.0
  harmonics:
    # Chosen: harmonics 1..8 fitted per period (0..4 reported, (3.53)-(3.62)); a record is
    # periodic-steady if no harmonic moves between its first and last period by more than
    # 1e-3 |Y1| plus 6 standard errors of one period's noise.
    n_fit_harmonics: 8
    steady_rel_tol: 1.0e-3
    steady_sigma: 6.0
  fit:
    # Chosen: orders n + m = 1..6 tried; every 4th frequency held out for the order choice and
    # for scoring; the smallest order within 5 % of the best held-out phase error is taken.
    max_degree: 6
    holdout_every: 4
    parsimony: 0.05
    # SK stopping rule: largest coefficient change <= 1e-12 of the largest coefficient, at most
    # 100 iterations (not converged: the order is rejected).
    sk_max_iter: 100
    sk_tol: 1.0e-12
    # Chosen: false, the thesis's SK alone.  SK's fixed point is biased by phase noise (the
    # benchmark: ~3 % on a 150 Hz pole at 1 % noise, removed by a Gauss-Newton polish on
    # (3.75)); at our measured noise (~2e-4 of |Y1|) the bias is far below the model error.
    polish: false

control:
  # Internal-model tracking control of the actuator, thesis chapter 4 (eqs. 4.1-4.33).  Plant:
  # the inner-loop-stabilized actuator of the `actuator:` section (input r - x_peq, output
  # x_p - x_peq), orifice sharpness from `volterra.k_tanh_per_m`.
  # Design model: `analytic` (linearization of (3.31)-(3.36)) or `identified` (c1 G(s) of the
  # identification strand's Wiener model, sec. 3.4, as the thesis designs on the identified
  # model).  Chosen: identified (3 poles; the ~1 kHz hydraulic mode is not in it, and every
  # design is still judged stable on the plant's own linearization and on both nonlinear
  # plants).  `analytic` is the fallback that needs no identification run.
  design_model: identified
  # Orifice of the "simulation" plant.  Chosen: the original orifice (3.26), the physical
  # dynamics (3.23)-(3.26) the thesis simulates (sec. 3.3.2); the smooth orifice (3.30) with
  # k = 1000 1/m is much less nonlinear at these spool excursions (k x_s ~ 0.15) and is used by
  # the error-GFRF stage, whose H1..H3 describe it.  `tanh` is allowed here too.
  orifice: sharp
  # Controller sample rate: 10 kHz (chosen; the thesis's xPC target rate is not given).
  sample_rate_Hz: 10000.0
  # RK4 steps of the plant per control sample, per orifice.  Chosen: 2 (20 kHz) for the smooth
  # orifice (20 steps per period of the ~1 kHz hydraulic mode); 4 (40 kHz) for the sharp one:
  # its kink costs RK4 order at each spool crossing, but the 15 s nonstationary max / RMS error
  # at 40 kHz agree with 160 kHz to 2e-7 relative (measured; 20 kHz: 6e-7).
  plant_substeps:
    tanh: 2
    sharp: 4
  reference:
    # (4.28) r = gamma_0 + gamma_1 cos(theta + psi_1).  Chosen: gamma_0 = 2 mm = x_peq (the
    # "positive offset" of Fig. 4.3 about which the valve swings) and gamma_1 = 1 mm: the piston
    # stays in 1..3 mm, the plant input stays near 1 mm, inside the valid region (the 1.75 mm
    # tones near resonance of Fig. 3.7 leave it); psi_1 = -pi/2 so that r(0) = x_peq (no step).
    offset_mm: 2.0
    amplitude_mm: 1.0
    phase_rad: -1.5707963267948966
    # Sec. 4.3.3: omega_1 fixed at 10 Hz.  Chosen: 5 s run, errors judged after 1 s (the
    # internal-model poles decay at 20 1/s: e^-20 of the transient is left).
    stationary: {f_start_Hz: 10.0, rate_Hz_per_s: 0.0, duration_s: 5.0, evaluate_after_s: 1.0}
    # Sec. 4.4.2: omega_1 rises linearly from 5 to 20 Hz at 1 Hz/s (15 s).  Chosen: errors
    # judged after 3 s: the designed decay is 15 1/s, but on the experiment plant the
    # high-order loop's start-up transient lasts to ~3 s (0.14 mm at 2-3 s, against 0.03 mm
    # later); judged after 2 s the experiment's reduction would read 21 % instead of ~80 %.
    nonstationary: {f_start_Hz: 5.0, rate_Hz_per_s: 1.0, duration_s: 15.0, evaluate_after_s: 3.0}
  stabilizer:
    # Pole placement (sec. 4.3.3): the design model's poles stay, each internal-model pole
    # j k w moves to -im_decay + j k w.  Chosen: 20 1/s (IM transients settle in ~0.25 s); the
    # observer's poles get real parts <= -200 1/s.  Reductions depend on these (report them).
    im_decay_per_s: 20.0
    observer_decay_per_s: 200.0
  # Order N of the high-order internal models (4.26)/(4.33): harmonics 0..N.  Chosen: 4, the
  # Volterra order of chapter 3.
  high_order_N: 4
  # Sweep N = 1..order_sweep_n_max for the claim "the reduction grows with N" (simulation).
  order_sweep_n_max: 6
  scheduling:
    # LMI gain scheduling (sec. 4.4.1): grid of speeds over the nonstationary range.
    # Chosen: 7 points (2.5 Hz apart), decay rate 15 1/s (below the 31 1/s of the lightly damped
    # hydraulic mode), 4 check speeds inside each interval, bound 0.5 x 15 1/s.
    n_grid: 7
    sigma_per_s: 15.0
    n_between: 4
    check_fraction: 0.5
  repetitive:
    # (4.27) for the 10 Hz reference (L = 1000 samples).  Chosen: K_r = 0.5, zero-phase
    # binomial Q with a 100 Hz cutoff (peaks at 0..40 Hz shrink with frequency, Fig. 4.3).
    gain: 0.5
    q_cutoff_Hz: 100.0
  analysis:
    # Frequency grid of margins and |F1| (4.21): up to just below Nyquist (size).
    f_max_Hz: 4990.0
    n_frequencies: 20000
    # Bode plot of Fig. 4.3 (size; 0.01 Hz resolves the RC peaks).
    bode_f_max_Hz: 50.0
    bode_n_frequencies: 5001
  spectra:
    # DFT/STFT axes of Figs. 4.4-4.9.  STFT (4.11): Gaussian window a(t) = exp(-t^2/(2 s^2)),
    # chosen s = 0.1 s (frequency resolution ~1.6 Hz, while omega_1 moves 0.1 Hz within s).
    # Window centres: n_stft_times evenly inside [evaluate_after_s + 4 s, duration - 4 s] (s =
    # stft_width_s; 4 s = 0.4 s).
    f_max_Hz: 100.0
    stft_width_s: 0.1
    n_stft_times: 4
    n_stft_frequencies: 401
  error_gfrf:
    # Predicted error spectrum (4.16)-(4.17) from F1..F3 (4.21)-(4.24) at harmonics 0..4.
    order: 3
    n_harmonics: 4
