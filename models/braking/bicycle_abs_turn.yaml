# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# ABS braking in a turn (§5.4, Fig. 6.68) with models/braking/bicycle_abs.yaml.
#
# The vehicle starts at rest (all states zero: starting from rest is not awkward here,
# the slips divide by max(v_t, v_eps) below 0.5 m/s) and the PI controller brings it to
# 50 km/h on a straight path (within 1.1e-3 m/s from 8 s on). The steering angle is
# ramped from 0 to 0.1 rad between t = 12 s and 12.5 s (0.2 rad/s at the road wheels);
# the speed dips by 0.038 m/s and recovers. Steady turn before braking: R = 30.70 m, yaw
# rate 0.4525 rad/s, lateral acceleration 6.3 m/s². At t = 17 s the ECU (1 ms, Eq. 6.75)
# disengages the engine and brakes the front wheel; the slip first reaches σ_low after
# 19 ms and then cycles through the band (307 cycles); the vehicle stops at t = 19.152 s
# after 14.92 m of path.
#
# Results (tests/validation/test_bicycle_braking.py; the intended path is the circle
# fitted to the trajectory between 15 s and 17 s): the ABS vehicle keeps turning (0.329 rad
# more yaw) but strays 1.271 m outwards from the arc (its largest deviation, at the
# stopping point): it does not stay in a 2.5 m wide lane centred on the arc, which it
# leaves by 2 cm (±1.25 m), whereas the chapter's Fig. 6.68a shows the ABS vehicle in its
# lane. The locked-wheel run (bicycle_locked_turn.yaml) strays 5.77 m, 4.5 times as far.
#
# Output every 1 ms, so that every ECU sample instant is a grid point (a grid value at a
# sample instant is the one after the sample). Solver LSODA: the generated Jacobian of
# this model is large and an implicit solver evaluates it after each of the 1 ms restarts
# (Radau: about 5500 evaluations, 27 s here); LSODA stays in its non-stiff mode while the
# ABS keeps the wheel turning and needs about 100 (4 s). rtol = atol = 1e-7 keeps the
# energy audit within 1.3e-6 of the kinetic energy; the stop point agrees with Radau's to
# 1 mm.
bgc: 1
scenario: bicycle_abs_turn
model: bicycle_abs.yaml
description: >
  From rest to 50 km/h on a straight path, steer 0.1 rad at t = 12 s, brake the front wheel
  with the hysteresis ABS (Eq. 6.75, 1 ms) at t = 17 s until the vehicle stops.
inputs:
  delta: {type: ramp, start: 12.0, slope: 0.2, stop: 12.5}
time: {end: 20.0, dt: 0.001}
solver: {method: LSODA, rtol: 1.0e-7, atol: 1.0e-7}
record: [states, efforts, flows, powers, energies, discrete, signals, sensors, inputs]
