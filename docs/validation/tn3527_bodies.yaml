# Cone-cylinders and tangent-ogive-cylinders alone at Mach 3.00 to 6.28: the body theory without fins.
source: >-
  C. A. Syvertson and D. H. Dennis, "A Second-Order Shock-Expansion Method Applicable to Bodies of Revolution Near
  Zero Lift", NACA TN 3527, 1956 (also NACA Report 1328, 1957), Tables I and II (experiment columns). Ames 10- by
  14-inch supersonic wind tunnel, sting-mounted strain-gage balance, nine angles of attack from -2 to +4 deg; the
  slopes and CPs are the alpha = 0 intercepts (the potential flow's, no crossflow drag). Polished steel models of
  1 in base diameter; Reynolds number on the diameter 790000 (Mach 3.00), 720000 (4.24), 350000 (5.05), 150000
  (6.28). Estimated maximum errors: C_N,alpha 0.15 (Mach 3.00, 4.24), 0.2 (5.05), 0.25 (6.28); CP 0.1, 0.1, 0.15,
  0.2 calibre. A US Government work.
reading: >-
  As transcribed from the report's page images by the hpr-sim project (github.com/nrdptel/hpr-sim,
  validation/fixtures/aero/tn3527-bodies.json), the experiment columns only; afterbodies of 2, 4, 6 and 10
  diameters were tested (the tables' 8-diameter rows are the method's alone).
reference:
  area: the base (cylinder's) cross-section, pi d^2 / 4
  length: d
  cp: calibres from the nose's vertex
geometry:
  noses: {cone: conical, ogive: tangent_ogive}      # circular-arc tangent ogives
  fineness: nose length over the base diameter
afterbody_calibres: [0, 2, 4, 6, 10]
# {nose: {fineness: {mach: [[C_N,alpha [1/rad], CP [calibres]] at each afterbody_calibres]}}}
experiment:
  cone:
    7:
      3.00: [[1.97, 4.75], [2.52, 5.56], [2.69, 5.63], [2.78, 5.85], [2.84, 6.32]]
      4.24: [[1.83, 4.61], [2.38, 5.55], [2.68, 6.00], [2.86, 6.40], [2.85, 6.39]]
      5.05: [[1.91, 4.71], [2.35, 5.45], [2.65, 5.86], [2.86, 6.28], [3.06, 6.55]]
      6.28: [[1.92, 4.74], [2.31, 5.40], [2.58, 5.80], [2.81, 6.31], [2.99, 6.74]]
    5:
      3.00: [[1.83, 3.35], [2.60, 4.04], [2.89, 4.46], [2.90, 4.53], [3.01, 4.88]]
      4.24: [[1.82, 3.26], [2.46, 4.02], [2.84, 4.47], [3.01, 4.98], [3.21, 5.39]]
      5.05: [[1.91, 3.38], [2.48, 3.99], [2.80, 4.54], [3.21, 5.08], [3.26, 5.25]]
      6.28: [[1.83, 3.25], [2.49, 4.12], [2.72, 4.48], [2.98, 4.95], [3.22, 5.32]]
    3:
      3.00: [[1.86, 2.08], [2.72, 2.70], [3.15, 3.10], [3.25, 3.10], [3.37, 3.51]]
      4.24: [[1.83, 2.19], [2.55, 2.68], [3.12, 3.18], [3.28, 3.35], [3.45, 3.82]]
      5.05: [[1.88, 2.10], [2.55, 2.52], [3.12, 3.23], [3.44, 3.37], [3.63, 3.82]]
      6.28: [[1.88, 2.03], [2.58, 2.52], [2.87, 3.16], [3.19, 3.50], [3.37, 3.77]]
  ogive:
    7:
      3.00: [[2.51, 3.79], [2.72, 4.12], [2.84, 4.32], [2.84, 4.40], [2.85, 4.55]]
      4.24: [[2.40, 3.70], [2.64, 4.08], [2.92, 4.76], [3.11, 4.98], [3.11, 5.16]]
      5.05: [[2.29, 3.75], [2.68, 4.32], [2.86, 4.86], [2.94, 5.10], [3.02, 5.23]]
      6.28: [[2.23, 3.65], [2.58, 4.20], [2.83, 4.70], [2.96, 5.10], [3.24, 5.58]]
    5:
      3.00: [[2.47, 2.70], [2.75, 3.02], [2.95, 3.35], [3.01, 3.50], [3.06, 3.75]]
      4.24: [[2.35, 2.70], [2.76, 3.15], [2.96, 3.50], [3.01, 3.75], [3.18, 4.09]]
      5.05: [[2.18, 2.70], [2.66, 3.20], [2.98, 3.73], [3.24, 3.85], [3.29, 4.06]]
      6.28: [[2.12, 2.62], [2.57, 3.13], [2.78, 3.60], [3.01, 4.00], [3.31, 4.32]]
    3:
      3.00: [[2.28, 1.65], [2.98, 2.12], [3.25, 2.45], [3.20, 2.49], [3.32, 2.60]]
      4.24: [[2.09, 1.58], [2.81, 2.17], [3.11, 2.44], [3.29, 2.75], [3.34, 3.12]]
      5.05: [[2.01, 1.47], [2.66, 2.25], [2.98, 2.75], [3.16, 3.15], [3.38, 3.60]]
      6.28: [[1.83, 1.53], [2.44, 2.10], [2.61, 2.45], [2.67, 2.66], [2.90, 3.05]]
