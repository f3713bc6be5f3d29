# Scripted attempt at the FRS dome knot (assets/exercises/frs-dome-knot.yaml): an instrument tie of
# the first, double throw. The left needle driver comes down over the left tail 7 cm from the
# dome axis, closes on it, lifts it and carries it over the right driver, whose closed jaws stand
# 3 cm right of the axis and 12 mm behind the thread as a post; it circles the post 1.5 times
# (10 mm radius); the right driver then opens, goes down over the right tail, closes on it and
# pulls it back through the wraps while the left driver pulls the other way (hands crossed).
# What the physics does with it (measured, README "Exercises"): the left driver grasps the tail;
# the stiff free thread (a 3-0 rod, E = 7 GPa, barely sags) slides through the eyelets as it is
# carried and leaves them at 1.2 s, so no wrap forms and no knot is tied.
# Closer passes (post 7 mm from the driver, or next to an eyelet) pinch the thread between two
# kinematic bodies and the step diverges. Jaws point down (x local = -z), open along y.
#   suturesim run frs-dome-knot --headless --script assets/trajectories/frs-dome-knot-attempt.yaml
# Format: exercises/trajectory.h (positions [m], times [s], jaw [rad]: 0 closed, 0.6 open).
keyframes:
  - {time: 0.000, instrument: left_driver, position: [-0.07000, 0.00000, 0.10250], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 0.350, instrument: left_driver, position: [-0.07000, 0.00000, 0.08650], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 0.450, instrument: left_driver, position: [-0.07000, 0.00000, 0.08650], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 0.650, instrument: left_driver, position: [-0.07000, 0.00000, 0.11200], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 0.950, instrument: left_driver, position: [0.02000, 0.01200, 0.11200], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.150, instrument: left_driver, position: [0.02000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.230, instrument: left_driver, position: [0.02293, 0.00493, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.310, instrument: left_driver, position: [0.03000, 0.00200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.390, instrument: left_driver, position: [0.03707, 0.00493, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.470, instrument: left_driver, position: [0.04000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.550, instrument: left_driver, position: [0.03707, 0.01907, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.630, instrument: left_driver, position: [0.03000, 0.02200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.710, instrument: left_driver, position: [0.02293, 0.01907, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.790, instrument: left_driver, position: [0.02000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.870, instrument: left_driver, position: [0.02293, 0.00493, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 1.950, instrument: left_driver, position: [0.03000, 0.00200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 2.030, instrument: left_driver, position: [0.03707, 0.00493, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 2.110, instrument: left_driver, position: [0.04000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 3.110, instrument: left_driver, position: [0.04000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 3.910, instrument: left_driver, position: [0.06000, 0.00000, 0.10000], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 4.510, instrument: left_driver, position: [0.07000, 0.00000, 0.10000], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 0.000, instrument: right_driver, position: [0.03000, 0.01200, 0.10600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 0.450, instrument: right_driver, position: [0.03000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 2.210, instrument: right_driver, position: [0.03000, 0.01200, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 2.410, instrument: right_driver, position: [0.03000, 0.00000, 0.09600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 2.610, instrument: right_driver, position: [0.03000, 0.00000, 0.08650], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.6}
  - {time: 2.710, instrument: right_driver, position: [0.03000, 0.00000, 0.08650], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 3.110, instrument: right_driver, position: [0.03000, 0.00000, 0.10400], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 3.910, instrument: right_driver, position: [0.00000, 0.00000, 0.10600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
  - {time: 4.510, instrument: right_driver, position: [-0.01000, 0.00000, 0.10600], orientation: {quaternion: [0.500000, -0.500000, 0.500000, 0.500000]}, jaw: 0.0}
