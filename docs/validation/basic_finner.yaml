# The Army-Navy Basic Finner in free flight (aeroballistic range), the multiple-fit coefficients.
source: >-
  A. D. Dupuis and W. Hathaway, "Aeroballistic Range Tests of the Basic Finner Reference Projectile at
  Supersonic Velocities", Defence Research Establishment Valcartier, DREV-TM-9703, August 1997
  (DTIC ADA636861; approved for public release). Table IX, "Six-degree-of-freedom aerodynamic coefficients,
  multiple fits" (PDF pp. 48-49); geometry from Table I and Fig. 2.
reading: >-
  Values as transcribed from Table IX by the RocketWright project
  (github.com/Nurozen/RocketWright, tests/validation/basic_finner_drev/, checked there against the PDF on
  2026-11-08). The single-shot fits of Table VII scatter by up to 50 % at one Mach number (the report puts it
  down to the shots flown at small yaw); the multiple fits, each over 2 to 4 shots, are the report's best values.
facility: aeroballistic range, 20 C and standard pressure (Reynolds number on the length 7e6 at Mach 1 to 3e7 at Mach 4.5)
reference:
  area: body cross-section, pi d^2 / 4
  length: d
  moment_reference_calibres: 5.50      # the CG, from the nose tip (Table I)
geometry:
  diameter_m: 0.030
  nose: {shape: conical, length_calibres: 2.836}       # 10 deg half-angle cone (20 deg total), tip radius 0.002 d
  body_length_calibres: 7.164                          # cylinder to 10 d overall
  fins:
    count: 4
    root_chord_calibres: 1.0
    tip_chord_calibres: 1.0
    span_calibres: 1.0                                 # exposed, from the body surface
    sweep_calibres: 0.0
    thickness_calibres: 0.08                           # at the trailing edge
    trailing_edge_at_base: true
    section: wedge                                     # a sharp leading edge, blunt trailing edge
    leading_edge_radius_calibres: 0.004                # the leading edge's radius (Table I)
# mach, mean squared total yaw [deg^2], C_X0 (zero-yaw axial force), C_N,alpha [1/rad], C_m,alpha about the CG [1/rad]
columns: [mach, dbsq_deg2, cx0, cn_alpha, cm_alpha]
points:
  - [1.077, 0.9, 0.863, 18.47, -52.648]
  - [1.293, 1.5, 0.731, 18.27, -50.968]
  - [1.832, 0.7, 0.585, 11.78, -27.976]
  - [2.375, 1.0, 0.484, 10.52, -18.904]
  - [2.718, 1.9, 0.435, 9.01, -15.199]
  - [3.147, 1.3, 0.373, 8.69, -12.456]
  - [3.734, 10.1, 0.309, 8.32, -9.533]
  - [4.300, 10.2, 0.271, 7.74, -7.853]
