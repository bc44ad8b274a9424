format: allmin-scenario/1
model: bundled
duration: 0.1
output_rate: 200
integrator: {kind: fixed_step, step: 1.0e-4}
forces: {muscles: true, joint_limits: false}
initial: {posture: {elbow_r_flex_ext: -10}, gamma: 0.02, settle: false}
stimulation: {default: 0.01, file: stim.csv, EE_r: {pulse: {start: 0.01, duration: 0.02, value: 1}},
              FF_r: {ramp: {start: 0, end: 0.05, from: 0, to: 1}}}
loads: [{name: push, body: pelvis, point: [0, 0, 0.1], frame: world,
         force: {times: [0, 0.05], values: [[0, 0, 0], [50, 0, 0]]}, torque: [0, 0, 0]}]
outputs: {paths: true, points: [{name: hand, body: hand_r, point: [0, 0, -0.05]}]}
==> stim.csv <==
# a stimulation file beside the scenario
time,EF_r,"EE_l"
0,0,0.5
0.05,1,0.25
0.1,0.5,0
