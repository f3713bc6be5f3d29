# Scripted trajectory for assets/scenes/pendulum.yaml (a 12 cm thread along x, pinned at the
# origin): the right needle driver closes on the free end (x = 0.12 m) before it falls, carries it
# 4 cm towards the pin and 2 cm up in a second (the thread sags between), turns the wrist a
# quarter turn, then lets go at 1.5 s and the thread swings.
#   suturesim run assets/scenes/pendulum.yaml --headless --duration 3 \
#     --script assets/trajectories/pendulum-lift.yaml --record out/lift.rec
# Format: exercises/trajectory.h (positions [m], times [s], jaw [rad]: 0 closed, 0.6 open).
keyframes:
  - time: 0
    instrument: right_driver
    position: [0.12, 0, 0]
    orientation: {axis: [1, 0, 0], angle: 0}
    jaw: 0
  - time: 1.0
    instrument: right_driver
    position: [0.08, 0, 0.02]
    orientation: {axis: [1, 0, 0], angle: 1.5707963}
    jaw: 0
  - time: 1.4
    instrument: right_driver
    position: [0.08, 0, 0.02]
    orientation: {axis: [1, 0, 0], angle: 1.5707963}
    jaw: 0
  - time: 1.5
    instrument: right_driver
    position: [0.08, 0, 0.02]
    orientation: {axis: [1, 0, 0], angle: 1.5707963}
    jaw: 0.6
