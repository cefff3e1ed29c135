$schema: "https://json-schema.org/draft/2020-12/schema"
description: IR imaging of the optical engine, segmentation, in-situ Planck thermometry and eta calibration (thesis sec. 2.3.2).
type: object
additionalProperties: false
required: [source, user, synthetic, processing, calibration, peers]
$defs:
  temperature: &temperature
    type: number
    minimum: 200
    maximum: 3000
  fraction: &fraction
    type: number
    minimum: 0
    maximum: 1
  point: &point
    type: array
    items: {type: number, minimum: -100, maximum: 100}
    minItems: 2
    maxItems: 2
properties:
  source:
    description: where the frames come from, synthetic (rendered here) or user (imaging.user)
    enum: [synthetic, user]
  user:
    type: object
    additionalProperties: false
    required: [path, window_mask, exclusion_mask]
    properties:
      path:
        description: user frames, an .h5 stack or a .csv manifest (empty unless source is user)
        type: string
        pattern: "^(?![\\s\\S]*\\n)(|[^\\n]*\\.(h5|csv))$"
      window_mask:
        description: window mask image (CSV manifest only; nonzero = inside the window)
        type: string
      exclusion_mask:
        description: exclusion mask image (CSV manifest only; nonzero = excluded)
        type: string
  synthetic:
    type: object
    additionalProperties: false
    required: [seed, true_eta, angles_cad, n_cycles, n_background_cycles, width_px, height_px,
               pixel_mm, layout, scene, camera]
    properties:
      seed:
        description: seed of the synthetic frames (structure, soot, noise)
        type: integer
        minimum: 0
        maximum: 4294967295
      true_eta:
        description: eta of (2.24) the frames are rendered with [-]
        type: number
        minimum: 0
        maximum: 1000
      angles_cad:
        description: imaged crank angles [CAD], sec. 2.3.2 (30..70 in 10 CAD steps)
        type: array
        items: {type: number, minimum: -200, maximum: 520}
        minItems: 2
        maxItems: 50
        uniqueItems: true
      n_cycles:
        description: frames per angle (consecutive cycles) [-], sec. 2.3.2 ten
        type: integer
        minimum: 2
        maximum: 100
      n_background_cycles:
        description: gas-free (motored) frames per angle [-], 0 for none
        type: integer
        minimum: 0
        maximum: 20
      width_px:
        description: frame width [px]
        type: integer
        minimum: 32
        maximum: 1280
      height_px:
        description: frame height [px]
        type: integer
        minimum: 32
        maximum: 1024
      pixel_mm:
        description: pixel size on the head [mm]
        type: number
        exclusiveMinimum: 0
        maximum: 5
      layout:
        type: object
        additionalProperties: false
        required: [intake_centers_mm, exhaust_centers_mm, spark_center_mm, spark_radius_mm,
                   exclusion_radius_mm]
        properties:
          intake_centers_mm:
            description: intake valve centres (x, y) [mm], intake side up
            type: array
            items: *point
            minItems: 1
            maxItems: 4
          exhaust_centers_mm:
            description: exhaust valve centres (x, y) [mm]
            type: array
            items: *point
            minItems: 1
            maxItems: 4
          spark_center_mm:
            description: spark plug centre (x, y) [mm]
            <<: *point
          spark_radius_mm:
            description: spark plug radius seen from below [mm]
            type: number
            minimum: 0
            maximum: 20
          exclusion_radius_mm:
            description: pixels within this radius of the spark plug are excluded [mm]
            type: number
            minimum: 0
            maximum: 25
      scene:
        type: object
        additionalProperties: false
        required: [T_head_K, T_intake_valve_K, T_exhaust_valve_K, T_spark_K, T_piston_K,
                   eps_background, eps_piston, tau_window, eps_dense, eps_sparse, dense_fraction,
                   soot_transition_mm, structure_length_mm, intake_bias, turnover_cad, front_mm,
                   cycle_scatter_rel]
        properties:
          T_head_K:
            description: "cylinder head temperature [K]"
            <<: *temperature
          T_intake_valve_K:
            description: "intake valve temperature [K]"
            <<: *temperature
          T_exhaust_valve_K:
            description: "exhaust valve temperature [K]"
            <<: *temperature
          T_spark_K:
            description: "spark plug temperature [K]"
            <<: *temperature
          T_piston_K:
            description: "piston crown temperature [K]"
            <<: *temperature
          eps_background:
            description: "grey emissivity of the sooted head and valves [-]"
            <<: *fraction
          eps_piston:
            description: "grey emissivity of the piston crown [-]"
            <<: *fraction
          tau_window:
            description: "window transmissivity in the band [-]"
            <<: *fraction
          eps_dense:
            description: "soot emissivity, dense soot of the unmixed zone [-]"
            <<: *fraction
          eps_sparse:
            description: "soot emissivity, sparse soot of the unmixed zone [-]"
            <<: *fraction
          dense_fraction:
            description: "share of the unmixed zone with dense soot [-]"
            <<: *fraction
          soot_transition_mm:
            description: width of the dense/sparse soot transition [mm]
            type: number
            minimum: 0
            maximum: 20
          structure_length_mm:
            description: correlation length of the mixed zone's random structure [mm]
            type: number
            exclusiveMinimum: 0
            maximum: 50
          intake_bias:
            description: bias of the mixed zone towards the intake side [field std per window radius]
            type: number
            minimum: 0
            maximum: 10
          turnover_cad:
            description: crank-angle period over which the structure turns over [CAD]
            type: number
            exclusiveMinimum: 0
            maximum: 10000
          front_mm:
            description: thickness of the mixing front [mm], 0 = sharp
            type: number
            minimum: 0
            maximum: 10
          cycle_scatter_rel:
            description: relative cycle-to-cycle scatter of the mixed-zone area [-]
            type: number
            minimum: 0
            maximum: 0.5
      camera:
        type: object
        additionalProperties: false
        required: [band_um, detector, saturation_T_K, bits, full_well_e, read_noise_counts,
                   row_noise_counts, col_noise_counts, hot_pixel_fraction, dead_pixel_fraction,
                   gap_mm, attenuation_length_mm]
        properties:
          band_um:
            description: spectral band [lambda_1, lambda_2] of the camera [um]
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 30}
            minItems: 2
            maxItems: 2
          detector:
            description: detector response kappa, photon (~ lambda) or thermal (flat)
            enum: [photon, thermal]
          saturation_T_K:
            description: "blackbody temperature at full scale [K]"
            <<: *temperature
          bits:
            description: quantization bits [-]
            type: integer
            minimum: 8
            maximum: 16
          full_well_e:
            description: electrons at full scale (shot noise) [e-]
            type: number
            minimum: 100
            maximum: 1000000000
          read_noise_counts:
            description: "read noise std [counts]"
            type: number
            minimum: 0
            maximum: 1000
          row_noise_counts:
            description: "row stripe noise std [counts]"
            type: number
            minimum: 0
            maximum: 1000
          col_noise_counts:
            description: "column stripe noise std [counts]"
            type: number
            minimum: 0
            maximum: 1000
          hot_pixel_fraction:
            description: "fraction of hot (saturated) pixels [-]"
            type: number
            minimum: 0
            maximum: 0.05
          dead_pixel_fraction:
            description: "fraction of dead (zero) pixels [-]"
            type: number
            minimum: 0
            maximum: 0.05
          gap_mm:
            description: ambient air gap at TDC between window and mirror [mm]
            type: number
            minimum: 0
            maximum: 1000
          attenuation_length_mm:
            description: attenuation length of the ambient air in the band [mm]
            type: number
            exclusiveMinimum: 0
            maximum: 1000000
  processing:
    type: object
    additionalProperties: false
    required: [median_px, beta, max_iterations, mixed_max_ratio, mixed_min_fraction,
               piston_margin_px]
    properties:
      median_px:
        description: median filter aperture [px] (OpenCV 16-bit median supports 3 and 5; 1 = off)
        enum: [1, 3, 5]
      beta:
        description: "weight of the intensity term in (2.30) [-]"
        <<: *fraction
      max_iterations:
        description: cap of the K-means iteration
        type: integer
        minimum: 1
        maximum: 1000
      mixed_max_ratio:
        description: a pixel darker than this times the piston counts as mixed-zone-like [-]
        type: number
        exclusiveMinimum: 1
        maximum: 100
      mixed_min_fraction:
        description: "fewest such pixels for a mixed zone to exist [-]"
        <<: *fraction
      piston_margin_px:
        description: window rim left out of the piston pixels [px]
        type: integer
        minimum: 0
        maximum: 50
  calibration:
    type: object
    additionalProperties: false
    required: [soot_emissivity, soot_emissivity_range, A3, T_piston_K, eta_step, front_band_px,
               level_radius_px, min_frames, interval_sigma, trusted_route]
    properties:
      soot_emissivity:
        description: soot emissivity of (2.31), U~_gas,1 = eps U~_1 [-], thesis 0.5
        type: number
        exclusiveMinimum: 0
        maximum: 1
      soot_emissivity_range:
        description: variants for the temperature route's systematic allowance [-]
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        minItems: 1
        maxItems: 5
      A3:
        description: A_3 of (2.32) held fixed, or null to fit it (needs three temperatures)
        type: [number, "null"]
        minimum: -100
        maximum: 100
      T_piston_K:
        description: "assumed piston temperature [K], Table 2.1 wall 400"
        <<: *temperature
      eta_step:
        description: grid step of the eta fit [-]
        type: number
        exclusiveMinimum: 0
        maximum: 5
      front_band_px:
        description: partial-pixel mixture fractions within this distance of the front [px]
        type: integer
        minimum: 0
        maximum: 20
      level_radius_px:
        description: radius of the local zone levels [px]
        type: integer
        minimum: 1
        maximum: 50
      min_frames:
        description: fewest estimates per angle in the eta fit
        type: integer
        minimum: 2
        maximum: 100
      interval_sigma:
        description: standard errors spanned by the statistical interval of eta
        type: number
        exclusiveMinimum: 0
        maximum: 10
      trusted_route:
        description: route fed to the valve-timing studies
        enum: [temperature, area_labels, area_partial]
  peers:
    type: object
    additionalProperties: false
    required: [slic_n_segments, slic_compactness, slic_cycles]
    properties:
      slic_n_segments:
        description: SLIC superpixels per frame
        type: integer
        minimum: 10
        maximum: 5000
      slic_compactness:
        description: SLIC compactness (intensity scaled to [0, 1])
        type: number
        exclusiveMinimum: 0
        maximum: 100
      slic_cycles:
        description: SLIC runs on the frames of this many first cycles (size)
        type: integer
        minimum: 1
        maximum: 100
