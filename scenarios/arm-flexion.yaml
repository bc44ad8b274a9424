# arm-flexion: the right elbow flexor EF_r fully stimulated from rest; every other muscle at a
# low stimulation (0.01). Pelvis fixed, gravity on, no contact. The elbow flexes within 0.2 s.
format: allmin-scenario/1
description: right elbow flexion by stimulating EF_r
model: bundled
duration: 0.5          # s
output_rate: 100       # Hz
integrator: {kind: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
initial:
  posture: {}          # neutral: standing upright, arms hanging
  gamma: 0.01          # every muscle starts in static equilibrium at this calcium level
stimulation:
  default: 0.01
  EF_r: 1.0
