format: allmin-scenario/1
description: the small two-link test model beside the scenario
model: arm.yaml
duration: 0.05
integrator: {kind: arkode_erk, rtol: 1.0e-5, atol: 1.0e-7}
initial: {posture: {elbow_flex_ext: -30, shoulder_flex_ext: 5}, settle: {tolerance: 1.0e-3, max_time: 1}}
stimulation: {flexor: {times: [0, 0.02, 0.04], values: [0, 1, 0]}, extensor: 0.1}
controllers:
  - {kind: lambda, muscles: [flexor, extensor], kp: 3, kd: 1, delay: 0.0, lambda: initial}
==> arm.yaml <==
# A small test model: upper arm on a universal shoulder, forearm on a revolute elbow, one
# flexor and one extensor. Numbers are round test values, not physiological data.
format: allmin-model/1
name: two_link_arm
units: {length: m, mass: kg, time: s, force: N, angle: deg}
gravity: [0, 0, -9.81]
root: {body: torso, mode: fixed, position: [0, 0, 1.2]}
limit_laws:
  range_of_motion: {k: 100, d: 0.001, thresholds: range}
  soft: {k: 15, d: 1, thresholds: zero}
muscle_parameters:
  dW_des: 0.45
  nu_des: 1.5
  nu_asc: 3.0
  A_rel0: 0.2
  B_rel0: 2.0
  S_e: 2.0
  F_e: 1.5
  L_PEE0: 0.95
  nu_PEE: 2.5
  F_PEE: 2.0
  dU_SEEnll: 0.0425
  dU_SEEl: 0.017
  dF_SEE0: 0.4
  D_SE: 0.3
  R_SE: 0.01
activation: {rho_model: rockenfeller_guenther_2018, M_H: 11.3, a0: 0.005, nu: 3, gamma_c: 1.37e-4, rho0: 5.27e4, k: 2.9}
bodies:
  - name: torso
    mass: 30
    geometry: {type: elliptic_cylinder, r_x: 0.1, r_y: 0.15, h_z: 0.5}
    com: [0, 0, 0.25]
  - name: upper_arm
    mass: 2
    geometry: {type: elliptic_cylinder, r_x: 0.04, r_y: 0.04, h_z: 0.3}
    d1: 0.15
    d2: 0.15
  - name: forearm
    mass: 1.5
    geometry: {type: elliptic_cylinder, r_x: 0.03, r_y: 0.03, h_z: 0.28}
    d1: 0.12
    d2: 0.16
    inertia: {Ixx: 0.01, Iyy: 0.01, Izz: 0.001, Ixy: 0, Ixz: 0, Iyz: 0}
joints:
  - name: shoulder
    type: universal
    parent: torso
    child: upper_arm
    location: [0, -0.2, 0.45]
    dofs:
      - {name: shoulder_abd_add, axis: [-1, 0, 0], range: [-10, 60]}
      - {name: shoulder_flex_ext, axis: [0, 1, 0], range: [-100, 10]}
  - name: elbow
    type: revolute
    parent: upper_arm
    child: forearm
    dofs:
      - {name: elbow_flex_ext, axis: [0, 1, 0], range: [-120, 10], limit: soft}
muscles:
  - name: flexor
    type: EF
    spans: [elbow_flex_ext]
    F_max: 1420
    l_CEopt: 0.1885
    dW_asc: 1.0
    l_SEE0: 0.1845
    path:
      origin: {body: upper_arm, point: [0.02, 0, -0.05]}
      deflections:
        - {body: upper_arm, ellipse: {center: [0.03, 0, -0.28], half_axes: [0, 0]}}
        - {body: forearm, point: [0.03, 0, -0.03]}
      insertion: {body: forearm, point: [0.02, 0, -0.1]}
  - name: extensor
    spans: [elbow_flex_ext]
    F_max: 1550
    l_CEopt: 0.171
    dW_asc: 0.525
    l_SEE0: 0.18
    overrides: {dW_des: 0.35}
    path:
      origin: {body: upper_arm, point: [-0.02, 0, -0.05]}
      deflections: []
      insertion: {body: forearm, point: [-0.025, 0, 0.02]}
