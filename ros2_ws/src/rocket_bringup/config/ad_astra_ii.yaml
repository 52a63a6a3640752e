# Ad Astra II on a Cesaroni O3400 Imax, launched at 85 degrees: the case study of
# "High-Fidelity Dynamics Modelling for the Design of a High-Altitude Supersonic
# Sounding Rocket" (the paper). Table and section numbers below are the paper's.
# Every value the paper leaves open is marked ASSUMED with the reason.
mission:
  name: ad_astra_ii_nominal
  seed: 20261212
  exchange_step_s: 0.01          # lockstep exchange step (DESIGN.md default)
  integration_substeps: 2        # RK4 sub-steps per exchange step (eq. 8), 5 ms
  max_time_s: 1500.0             # safety stop; the nominal flight lands well before
  pad_hold_s: 0.0                # at rest on the rail before ignition, every sensor streaming (e.g. 10 for an
                                 # estimator's alignment); 0: t = 0 is ignition, as in the paper
  co_simulation: coefficient_hold  # aero coefficients + slopes held, loads re-evaluated per RK4 stage
  participant_timeout_s: 5.0     # wall-clock time a participant may be silent in lockstep

launch:
  # ASSUMED: the paper names Victoria, Australia, not the site.
  latitude_deg: -36.85
  longitude_deg: 143.75
  altitude_m: 220.0              # above the WGS-84 ellipsoid
  elevation_deg: 85.0            # Section 3.7
  azimuth_deg: 0.0               # ASSUMED: north
  rail_length_m: 6.0             # ASSUMED: not given; a 6 m rail is usual for a 98 mm O motor

earth:
  model: wgs84                   # 'spherical' = the paper's spherical gravitation, for comparison
  rotation: true

environment:
  atmosphere: us76               # or mil_hdbk_310 (see mil_hdbk_310 below)
  mil_hdbk_310: {extreme: high_temperature, frequency_percent: 1, extreme_altitude_km: 10}
  wind:
    model: none                  # nominal flight: no wind (Section 3.7 comparison)
    # constant / power_law / logarithmic: speed_mps at reference_height_m, from_direction_deg (FROM, cw from N)
  gust:                          # 1-cosine gust, eq. 9 (Simulink Discrete Wind Gust defaults)
    enabled: false
    start_time_s: 5.0
    length_m: [120.0, 120.0, 80.0]
    amplitude_mps: [3.5, 3.5, 3.0]
  turbulence:                    # von Karman, eqs 10-15, MIL-HDBK-1797 scales and intensities
    enabled: false               # --set environment.turbulence.enabled=true for the moderate case
    probability_of_exceedance: 0.001   # moderate
    wind_at_20ft_mps: 15.432     # moderate, 30 kt (JSBSim / MIL-F-8785C convention)
    angular_rates: true          # span b = fin tip-to-tip span unless span_m is given

vehicle:
  name: Ad Astra II
  materials:                     # Table 7
    s_glass: {density_kgpm3: 2480.0, youngs_modulus_pa: 8.55e+10, poisson_ratio: 0.22}
    al_6061_t6: {density_kgpm3: 2700.0, youngs_modulus_pa: 6.89e+10, poisson_ratio: 0.33}
  nose:
    length_m: 0.695              # Table 4
    shape: von_karman            # ASSUMED: the nose shape is not given (also: tangent_ogive, conical, or
                                 # profile with profile: {stations_m: [0, ...], radii_m: [0, ...]} from the tip)
    material: s_glass
  body:
    diameter_m: 0.131            # Table 4
    length_m: 2.115
    wall_thickness_m: 0.00191
    material: s_glass
  boattail:
    length_m: 0.131              # Table 4
    aft_diameter_m: 0.104        # ASSUMED: just over the 98 mm motor case
    material: al_6061_t6         # Section 3.8: the boattail is aluminium
  fins:
    count: 3
    root_chord_m: 0.445          # Table 4, exposed
    tip_chord_m: 0.075
    span_m: 0.195                # "exposed fin surface area 0.152 m^2" read as three fins: 0.152/3/((0.445+0.075)/2)
    sweep_length_m: 0.370        # ASSUMED: unswept trailing edge (root - tip chord)
    thickness_m: 0.0051
    root_leading_edge_from_nose_m: 2.365  # ASSUMED: root trailing edge at the body-tube aft end (2.810 m)
    section: flat_plate          # flat_plate | airfoil | wedge | double_wedge | hexagonal (rocket_aero README)
    leading_edge: rounded        # flat_plate only: rounded | square (the trailing edge the same by default)
    material: s_glass
  rail_buttons:                  # ASSUMED: two 1515-size buttons (15.9 mm x 12.2 mm)
    count: 2
    diameter_m: 0.0159
    height_m: 0.0122
  components:
    # Tables 8 and 9. Table 9's radii for the main chute, avionics and payload exceed the
    # tube's inner radius (63.6 mm), so they are read as diameters; inertias follow from the
    # dimensions as solid cylinders (Table 9's payload 176 kg m^2 is impossible for 4.4 kg
    # in 0.65 m: its dimensions give about 0.17 kg m^2).
    - {name: drogue_chute, mass_kg: 0.045, length_m: 0.08, radius_m: 0.0225, position_from_nose_m: 0.235}
    - {name: main_chute, mass_kg: 0.879, length_m: 0.21, radius_m: 0.060, position_from_nose_m: 0.694}
    - {name: avionics, mass_kg: 1.4, length_m: 0.4, radius_m: 0.062, position_from_nose_m: 1.19}
    - {name: payload, mass_kg: 4.4, length_m: 0.65, radius_m: 0.0545, position_from_nose_m: 1.59}
    # Internal structure from its geometry (computed, S-glass 2480 kg/m^3):
    # motor mount tube OD 102 mm x 1.91 mm x 1.239 m -> 1.87 kg; centring rings (Table 4,
    # 4.67 mm) between 102 mm and the 127.2 mm tube bore, three of them -> 0.13 kg.
    - {name: motor_mount_tube, mass_kg: 1.87, length_m: 1.239, radius_m: 0.051, position_from_nose_m: 2.4275}
    - {name: centring_rings, mass_kg: 0.13, length_m: 1.0, radius_m: 0.0635, position_from_nose_m: 2.40}
    # CLOSURE (DESIGN.md): couplers, bulkheads, recovery hardware, fasteners. Sized so that
    # the dry mass and CG reproduce the paper's CG travel 2.0965 m -> 1.9288 m (Section 3.2)
    # with the motor file's 11.272 kg of propellant at 2.4275 m.
    - {name: other_hardware, mass_kg: 0.772, length_m: 0.3, radius_m: 0.06, position_from_nose_m: 2.355}
  motor:
    eng_file: motors/Cesaroni_O3400-IM.eng
    rse_file: motors/Cesaroni_O3400-IM.rse   # propellant mass column (not Table 10, whose masses sit one row late)
    position_from_nose_m: 2.4275   # Table 8
    grain_outer_radius_m: 0.0392125          # Table 11
    grain_initial_inner_radius_m: 0.0176456
    grain_length_m: 1.238504
    case_radius_m: 0.049
    thrust_misalignment_pitch_deg: 0.0
    thrust_misalignment_yaw_deg: 0.0

aero:
  database: generated            # semi-empirical generator (rocket_aero); or a database file
  surface_roughness_m: 2.0e-5   # mass-production paint (Hoerner, physics-notes 5.3)
  mach_points: [0.0, 0.3, 0.5, 0.7, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.5, 2.2, 2.6]  # Section 3.3, plus 0 for the pad and descent
  alpha_points_deg: [0.0, 1.2, 2.4, 4.0]   # Section 3.3 incidences, extended to 4 deg
  mass_points: 16                # moment tables across 16 CG positions (Section 2.3.2)

structure:                       # beam FE model, modes and aeroelastic coupling (rocket_aero README)
  element_size_m: 0.03           # converged: f1 to 1e-5 (mesh table in the rocket_aero README)
  modes: 4                       # elastic modes retained per bending plane
  basis_size: 8                  # SVD basis over the burn (eqs 41-43)
  snapshots: 8
  damping_ratio: 0.02            # ASSUMED: 1-3 % is typical of composite airframes
  coupling: one_way              # the paper's Section 2.8: deformed-shape loads fed into the flight

recovery:
  drogue:
    type: disk_gap_band          # Section 3.4
    cd0: 0.55                    # Section 3.4, mid-range of Table 2
    diameter_m: 0.9              # ASSUMED: ~32 m/s at sea level for 22.3 kg (eq. 32)
    inflation_exponent: 1.0      # beta = 1, slotted canopy (eq. 30)
    fill_index_n: 8.0            # ASSUMED: n of eq. 31; Knacke's ribbon value (no DGB value was found)
    trigger: apogee
    deploy_delay_s: 1.0          # ASSUMED: ejection delay after apogee detection
  main:
    type: disk_gap_band          # Section 3.4: the DGB "can act ... also as a main chute"
    cd0: 0.55
    diameter_m: 3.0              # ASSUMED: ~10 m/s at touchdown
    inflation_exponent: 1.0
    fill_index_n: 8.0
    trigger: altitude
    deploy_altitude_m: 450.0     # above the launch site
    deploy_delay_s: 0.0

sensors:                         # parts and sources of every value: rocket_virtual_sensor/README.md
  imu:                           # TDK InvenSense ICM-42688-P (datasheet DS-000347 rev 1.8)
    frame_id: imu_link
    rate_hz: 400.0               # 4 samples per exchange step
    position_from_nose_m: 1.19   # avionics bay (Table 8), about 0.8 m ahead of the lift-off CG
    radial_offset_m: [0.0, 0.0]
    accel:
      range: 156.9064            # +-16 g full scale
      resolution_bits: 16
      noise_density: 6.9e-4      # 70 ug/rtHz
      bias_turn_on_sigma: 0.098  # zero-g offset tolerance +-20 mg read as 2 sigma
      bias_instability: 4.0e-4   # ASSUMED: about 40 ug, typical Allan floor of this class
      bias_correlation_time_s: 100.0
      scale_factor_ppm: [5000.0, -3000.0, 2000.0]   # sensitivity tolerance +-0.5 %, x at the limit
      misalignment_mrad: [8.0, -6.0, 5.0]           # cross-axis sensitivity +-2 %
    gyro:
      range: 34.9066             # +-2000 dps
      resolution_bits: 16
      noise_density: 4.9e-5      # 2.8 mdps/rtHz
      bias_turn_on_sigma: 4.4e-3 # zero-rate offset +-0.5 dps read as 2 sigma
      bias_instability: 2.4e-5   # ASSUMED: 5 deg/h, typical Allan floor of this class
      bias_correlation_time_s: 100.0
      scale_factor_ppm: [2000.0, -1500.0, 1000.0]   # sensitivity tolerance +-0.5 %
      misalignment_mrad: [4.0, -3.0, 3.0]           # cross-axis sensitivity +-1.25 %
      g_sensitivity: 1.7e-4      # ASSUMED: 0.1 dps/g, typical of MEMS gyros
  gnss:                          # u-blox NEO-M9N class (datasheet UBX-19014285), CoCom limits
    frame_id: gnss_link
    rate_hz: 10.0
    latency_s: 0.05              # ASSUMED: solution latency of this class
    horizontal_sigma_m: 1.5      # CEP 1.5 m
    vertical_sigma_m: 3.0
    velocity_sigma_mps: 0.05     # velocity accuracy 0.05 m/s
    export_limits: {altitude_m: 18000.0, speed_mps: 515.0, logic: or}
    max_acceleration_mps2: 200.0 # ASSUMED high-dynamics receiver; the NEO-M9N's 4 g would lose lock all boost
    reacquisition_s: 1.0         # reacquisition 1 s
  baro:                          # TE MS5611-01BA03 at OSR 4096
    frame_id: baro_link
    rate_hz: 50.0
    noise_pa: 1.2                # 0.012 mbar RMS
    lag_s: 0.05                  # ASSUMED static-port lag
    resolution_pa: 1.2
  mag:                           # ST LIS3MDL at +-4 gauss; field: WMM2025 (pygeomag)
    frame_id: mag_link
    rate_hz: 50.0
    date_decimal_year: 2026.95
    noise_t: 3.2e-7              # 3.2 mgauss RMS
    hard_iron_t: [2.0e-6, -1.0e-6, 0.5e-6]          # ASSUMED installation offsets
    soft_iron: [[1.02, 0.01, 0.0], [0.01, 0.98, 0.0], [0.0, 0.0, 1.0]]   # ASSUMED
  navigation:
    enabled: true
    rate_hz: 50.0
    use_baro: true
    use_mag: true
    use_model: true
    process_noise_scale: 3.0
    initial_attitude_sigma_deg: 0.2

recorder:
  output_dir: runs

dispersion:                      # Monte Carlo (rocket-twin mc / make mc): the paper's Table 6, applied as Table 3
  sampler: mc                    # mc | lhs | sobol (scipy.stats.qmc)
  flights: 1000                  # --flights overrides
  batch_size: 64                 # flights per Dask task
  variables:                     # this mapping replaces the default set as a whole
    drag_factor: {distribution: normal, mean: 1.0, sigma: 0.004}            # multiplication
    normal_force_factor: {distribution: normal, mean: 1.0, sigma: 0.0315}   # Table 6 "lift coefficient"
    cg_factor: {distribution: normal, mean: 1.0, sigma: 0.00612}
    parachute_cd_factor: {distribution: normal, mean: 1.0, sigma: 0.1}
    thrust_factor: {distribution: normal, mean: 1.0, sigma: 0.0011}
    elevation_offset_deg: {distribution: normal, mean: 0.0, sigma: 1.0}     # addition
    azimuth_offset_deg: {distribution: normal, mean: 0.0, sigma: 1.0}
    # beyond the paper, e.g.: dry_mass_factor, total_impulse_factor, burn_time_factor, ejection_delay_s,
    # wind_speed_factor, wind_direction_offset_deg, added_wind_speed_mps, added_wind_from_deg,
    # atmosphere: {distribution: choice, values: [us76, hot_day, cold_day]}, turbulence_intensity_factor
