# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# V8 two-stroke engine starting on its transmission line (chapter §1.11-1.12,
# Fig. 6.23-6.25): eight library cylinders (models/lib/engine_cylinder.yaml; its
# header gives the cylinder's physics, sign conventions, sources and the chapter's
# typos) on one crankshaft 1-junction, a flywheel, a starter, the engine block,
# and the driveline behind a clutch: gearbox, propeller shaft, differential and the
# vehicle's inertia seen at the wheels.
#
#   Sf:starter -> 0_st{MR:pinion} -> 1_crank{I:flywheel, R:bearing} -> cyl1..cyl8.crank
#   cyl1..cyl8.heat -> 0_block{C:block, MSf:cooling}
#   1_crank -> 0_clutch -> 1_slip{C:clutch_spring, R:clutch_damper}
#              0_clutch -> 1_gear_in{I:gear_in} -> TF:gearbox -> 1_gear_out -> 0_prop
#              0_prop -> 1_twist{C:prop_spring, R:prop_damper} ; 0_prop -> 1_diff -> TF:differential
#              -> 1_wheels{I:vehicle, R:road}
#
# Crank offsets. Cylinder k is at θ_k = theta − (k − 1)·45° from its own TDC
# (parameter phase of the cylinder): cylinder 1 at TDC at the start, each next one
# 45° behind (§1.11), so that the cylinders fire in the order 1, 2, ..., 8, one every
# 45° of crank: a two-stroke V8 (see the cylinder's header for why two-stroke). Each
# cylinder's initial volume, mass and energy follow from its piston position and
# P_0, T_0 (Eq. 6.24) inside the cylinder.
#
# Starter. The chapter's self-motor "supplies a fixed angular velocity ω_st for a
# few cycles". An ideal flow source on the crankshaft would put the flywheel in
# derivative causality and could never be switched off, so the starter is a flow
# source ω_st behind its pinion: an overrunning (one-way) coupling MR of resistance
# R_st that passes torque R_st (ω_st − ω) only while the starter is faster than the
# crank, and nothing once the engine runs faster or the starter is switched off. The
# event `starter_off` switches it off after the first three engine cycles (three
# revolutions: one cycle per revolution of a two-stroke), and the fuel-air ratio
# drops from the start-up value alpha_start to the regulated throttle·alpha_max.
#
# Clutch (§1.11). The clutch's torsional stiffness and damping K_c, R_c scale with
# the clutch pedal, the input `clutch` (0: unclutched, 1: clutched; in between:
# partially), as a modulated C and R whose laws read it: a scenario moves the pedal
# within a run (a `table` input; models/engine/v8_clutch.yaml). The spring's
# displacement is the clutch's wind-up, the integral of the slip ω − ω_g; while the
# clutch is open it would collect the whole slip angle, so the event `clutch_touch`
# zeroes it when the pedal starts to engage (plates touching untwisted; the event's
# energy jump is in audit.reset, ½ K_c·clutch·q² at that instant, nearly nothing).
# A modulated C does not conserve energy: its energy ½ K_c·clutch·q² changes with the
# pedal at a fixed wind-up, a power ½ K_c (d clutch/dt) q² that no port supplies or
# absorbs. bgc says so when it compiles the model (warning BGC407 naming
# clutch_spring) and the energy audit reports it as its own term, audit.modulation.
# (The modulated R is no such problem: its power R_c·clutch·slip² is dissipation.)
# With the pedal partly down the torque is K_c·clutch·(wind-up) + R_c·clutch·slip,
# the chapter's crude partial clutch: a stiff, damped link whose stiffness follows
# the pedal, not a friction clutch with a slip limit (the driveline models refine it).

# Peak pressure at no load (the chapter's Figs. 6.24-6.25: "only about 40 bars because
# the engine is running unloaded"). In v8_start (30 % throttle, no load) cylinder 1's
# peak is 41 bar at 266 rad/s (0.34 s), then falls as the unloaded engine speeds up:
# 35.5 bar at 315 rad/s, 29.7 at 405, 26.9 at 525 rad/s (the last revolution at 2 s).
# The cause is the charge, not the intake pressure: the ports' open interval is fixed in
# crank angle and their flow is near choked, so the charge taken in per revolution falls
# about as 1/ω (0.82 g at 266 rad/s, 0.38 g at 525 rad/s), and with it the fuel (the
# throttle sets the fuel-air ratio, §1.8.3, not the air) and the heat released per
# cycle. The 1.5-bar scavenge supply (the cylinder's header) raises the charge; at P_0
# the engine barely overcomes its friction. So ~27 bar is what this engine gives at the
# speed where it settles unloaded (about 5000 rpm, high for an idle because only the
# fuel-air ratio is throttled), of the order of part-load peak pressures of SI engines;
# the chapter's steady speed is not given (its figures and Table 6.1 are lost). Not a
# modelling error, so not changed: a load (clutch engaged, road resistance) or a speed
# governor on the fuel holds the engine at a lower speed, where the charge and the peak
# are higher (tests/validation/test_engine_v8.py checks the trend on the run-up).
#
# Gearbox and differential are ideal transformers (a simple gearbox: the driveline
# models refine it), speed out = speed in / ratio.
#
# Plots (after `python -m bgc simulate models/engine/v8_start.yaml`):
#   python -m bgc plot outputs/v8_start.h5 rpm --to 0.6                        (crank speed, Fig. 6.24b)
#   python -m bgc plot outputs/v8_start.h5 cyl1.P_bar cyl2.P_bar --to 0.4        (pressures of two cylinders, Fig. 6.24a)
#   python -m bgc plot outputs/v8_start.h5 cyl1.P_bar --x cyl1.V_cm3 --from 1.9     (steady P-V loop, Fig. 6.25b)
#   python -m bgc plot outputs/v8_start.h5 starter_torque engine_torque --to 0.6 (torques, Fig. 6.24b)
bgc: 1
model: v8_engine
description: >
  V8 two-stroke engine start-up on the transmission line (§1.11-1.12, Fig. 6.23):
  eight library cylinders 45° apart on one crankshaft with flywheel, starter,
  shared engine block, clutch (pedal-modulated C and R), gearbox, propeller shaft,
  differential and vehicle inertia.
inputs:
  clutch:  {unit: "1", default: 0, description: "clutch pedal: 0 unclutched (disengaged), 1 clutched, in between partially (§1.12: disengaged at start-up)"}
parameters:
  J_fw:    {value: 0.4, unit: kg*m^2, description: "flywheel and crankshaft moment of inertia (J_fw of Fig. 6.23)",
            source: "estimate: flywheel of a 4-litre V8 with its crankshaft; chosen for this example"}
  b_crank: {value: 0.1, unit: N*m*s/rad, description: "viscous friction of the crankshaft bearings",
            source: "estimate: about 16 N m at 1500 rpm, the order of the bearing share of the friction mean effective pressure (Heywood 1988, §13.6); chosen for this example"}
  w_st:    {value: 20.94, unit: rad/s, description: "starter speed at the crank ω_st (200 rpm)",
            source: "cranking speeds of spark-ignition engines are 100-200 rpm (Bosch Automotive Handbook, starting systems); chosen for this example"}
  R_st:    {value: 200.0, unit: N*m*s/rad, description: "stiffness of the starter's speed control at the crank: torque per rad/s below ω_st",
            source: "chosen so that the starter holds the crank within a few rad/s of ω_st against the compression torques (a few hundred N m); chosen for this example"}
  n_start: {value: 3.0, unit: "1", description: "engine cycles (revolutions, two-stroke) with the starter on", source: "chapter §1.12"}
  throttle: {value: 0.3, unit: "1", description: "throttle setting (30 %, §1.12)", source: "chapter §1.12"}
  alpha_max: {value: 0.08, unit: "1", description: "fuel-air ratio at full throttle (≈ 1/12.5, a rich full-load mixture)",
              source: "Heywood 1988, §7.1 (maximum-power mixtures about 12-13 air-fuel ratio); chosen for this example"}
  alpha_start: {value: 0.048, unit: "1", description: "fuel-air ratio while the starter runs (start-up enrichment)",
                source: "chapter §1.12: high fuel at start-up; twice the regulated 0.3·0.08, chosen for this example (with 0.08 the first firings reach 140 bar and 5000 K)"}
  C_b:     {value: 36800.0, unit: J/K, description: "heat capacity of the engine block (8 × the single cylinder's 4600 J/K)",
            source: "80 kg of cast iron, c_p ≈ 0.46 kJ/(kg K) (Çengel & Boles, Table A-3); chosen for this example"}
  lam_ba:  {value: 160.0, unit: W/K, description: "block-to-air heat transfer coefficient (8 × 20 W/K, Eq. 6.37)",
            source: "as models/engine/single_cylinder.yaml; chosen for this example"}
  T_0:     {value: 288.15, unit: K, description: "ambient temperature", source: "ISO 2533 standard atmosphere, sea level"}
  K_c:     {value: 5000.0, unit: N*m/rad, description: "torsional stiffness of the engaged clutch (K_c of Fig. 6.23)",
            source: "order of clutch-damper spring rates, 10-30 N m/deg (Gillespie, Fundamentals of Vehicle Dynamics; chosen for this example)"}
  R_c:     {value: 5.0, unit: N*m*s/rad, description: "torsional damping of the engaged clutch (R_c of Fig. 6.23)", source: "chosen for this example"}
  J_gi:    {value: 0.02, unit: kg*m^2, description: "clutch disc and gearbox input inertia", source: "estimate; chosen for this example"}
  i_gear:  {value: 3.5, unit: "1", description: "gearbox ratio (first gear)", source: "typical first-gear ratio; chosen for this example"}
  K_t:     {value: 10000.0, unit: N*m/rad, description: "propeller shaft torsional stiffness (K_t of Fig. 6.23)", source: "estimate; chosen for this example"}
  R_t:     {value: 2.0, unit: N*m*s/rad, description: "propeller shaft torsional damping (R_t of Fig. 6.23)", source: "estimate; chosen for this example"}
  i_diff:  {value: 3.7, unit: "1", description: "final drive (differential) ratio", source: "typical passenger-car final drive; chosen for this example"}
  J_veh:   {value: 136.0, unit: kg*m^2, description: "vehicle mass and wheels seen at the axle, m r_w² + 4 J_w (1400 kg, r_w = 0.3 m)",
            source: "estimate; chosen for this example"}
  b_road:  {value: 5.0, unit: N*m*s/rad, description: "rolling and driveline resistance at the axle (viscous)", source: "estimate; chosen for this example"}
discrete:
  starter_on: {initial: 1, description: "1 while the starter runs"}
signals:
  alpha_cmd: {type: function, expr: "if_(starter_on > 0.5, alpha_start, throttle*alpha_max)",
              description: "fuel-air ratio: enriched during start-up, then set by the throttle"}
  starter_torque: {type: function, expr: "pinion.e", description: "torque of the starter on the crank [N m]"}
  engine_torque: {type: function,
                  expr: "-(cyl1.crank.in.e + cyl2.crank.in.e + cyl3.crank.in.e + cyl4.crank.in.e + cyl5.crank.in.e + cyl6.crank.in.e + cyl7.crank.in.e + cyl8.crank.in.e)",
                  description: "torque of the eight cylinders on the crankshaft [N m]"}
  rpm: {type: function, expr: "flywheel.f*30/pi", description: "crank speed [rpm]"}
  clutch_torque: {type: function, expr: "clutch_spring.e + clutch_damper.e",
                  description: "torque the clutch transmits to the gearbox input [N m]"}
events:
  starter_off: {when: "flywheel.q - 2*pi*n_start", direction: rising, set: {starter_on: 0},
                description: "after the first three engine cycles: starter off, fuel regulated"}
  clutch_touch: {when: "clutch - 1e-6", direction: rising, set: {clutch_spring.q: 0},
                 description: "the pedal starts to engage the clutch: the plates touch untwisted (wind-up zeroed)"}
instances:
  cyl1: {model: ../lib/engine_cylinder.yaml, parameters: {phase: 0.000000000}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 1: at 0° from its TDC at the start"}
  cyl2: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -0.785398163}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 2: at -45° from its TDC at the start"}
  cyl3: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -1.570796327}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 3: at -90° from its TDC at the start"}
  cyl4: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -2.356194490}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 4: at -135° from its TDC at the start"}
  cyl5: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -3.141592654}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 5: at -180° from its TDC at the start"}
  cyl6: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -3.926990817}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 6: at -225° from its TDC at the start"}
  cyl7: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -4.712388980}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 7: at -270° from its TDC at the start"}
  cyl8: {model: ../lib/engine_cylinder.yaml, parameters: {phase: -5.497787144}, inputs: {theta: flywheel.q, alpha: alpha_cmd},
          description: "cylinder 8: at -315° from its TDC at the start"}
elements:
  starter:  {type: Sf, flow: w_st, description: "starter motor speed at the crank (the chapter's ω_st)"}
  j_st:     {type: "0", description: "starter pinion torque; flows ω_st = (ω_st − ω) + ω"}
  pinion:   {type: MR, effort: "starter_on*R_st*max(f, 0)",
             description: "overrunning starter coupling: torque R_st (ω_st − ω) while the starter is faster and on"}
  j_crank:  {type: "1", description: "crankshaft angular speed ω (the crankshaft 1-junction of Fig. 6.23)"}
  flywheel: {type: I, inertia: J_fw, description: "flywheel and crankshaft (state: angular momentum; flywheel.q = crank angle)"}
  bearing:  {type: R, resistance: b_crank, description: "crankshaft bearing friction"}
  j_block:  {type: "0", description: "engine block temperature"}
  block:    {type: C, effort: "T_0*exp(q/C_b)", description: "thermal capacity of the block: T_b = T_0 exp(S/C_b)"}
  cooling:  {type: MSf, flow: "-lam_ba*(block.e - T_0)/block.e", description: "cooling to the air, Ṡ = −λ_ba (T_b − T_0)/T_b"}
  j_clutch: {type: "0", description: "clutch torque; flows ω = (ω − ω_g) + ω_g"}
  j_slip:   {type: "1", description: "clutch slip speed ω − ω_g"}
  clutch_spring: {type: C, stiffness: "K_c*clutch", description: "clutch torsional stiffness K_c·pedal (modulated C)"}
  clutch_damper: {type: R, resistance: "R_c*clutch", description: "clutch torsional damping R_c·pedal (modulated R)"}
  j_gear_in: {type: "1", description: "gearbox input speed ω_g"}
  gear_in:  {type: I, inertia: J_gi, description: "clutch disc and gearbox input inertia"}
  gearbox:  {type: TF, ratio: "i_gear", description: "gearbox: torque in = i_gear·torque out, speed out = speed in / i_gear"}
  j_gear_out: {type: "1", description: "gearbox output speed"}
  j_prop:   {type: "0", description: "propeller shaft torque"}
  j_twist:  {type: "1", description: "propeller shaft twist rate"}
  prop_spring: {type: C, stiffness: K_t, description: "propeller shaft torsional stiffness"}
  prop_damper: {type: R, resistance: R_t, description: "propeller shaft torsional damping"}
  j_diff:   {type: "1", description: "differential input speed"}
  differential: {type: TF, ratio: "i_diff", description: "final drive: axle speed = input speed / i_diff"}
  j_wheels: {type: "1", description: "axle (driven wheels) speed"}
  vehicle:  {type: I, inertia: J_veh, description: "vehicle inertia at the axle"}
  road:     {type: R, resistance: b_road, description: "road and rolling resistance at the axle"}
bonds:
  - starter -> j_st
  - j_st -> pinion
  - j_st -> j_crank
  - j_crank -> flywheel
  - j_crank -> bearing
  - j_crank -> cyl1.crank
  - j_crank -> cyl2.crank
  - j_crank -> cyl3.crank
  - j_crank -> cyl4.crank
  - j_crank -> cyl5.crank
  - j_crank -> cyl6.crank
  - j_crank -> cyl7.crank
  - j_crank -> cyl8.crank
  - cyl1.heat -> j_block
  - cyl2.heat -> j_block
  - cyl3.heat -> j_block
  - cyl4.heat -> j_block
  - cyl5.heat -> j_block
  - cyl6.heat -> j_block
  - cyl7.heat -> j_block
  - cyl8.heat -> j_block
  - j_block -> block
  - cooling -> j_block
  - j_crank -> j_clutch
  - j_clutch -> j_slip
  - j_slip -> clutch_spring
  - j_slip -> clutch_damper
  - j_clutch -> j_gear_in
  - j_gear_in -> gear_in
  - {from: j_gear_in, to: gearbox.in}
  - {from: gearbox.out, to: j_gear_out}
  - j_gear_out -> j_prop
  - j_prop -> j_twist
  - j_twist -> prop_spring
  - j_twist -> prop_damper
  - j_prop -> j_diff
  - {from: j_diff, to: differential.in}
  - {from: differential.out, to: j_wheels}
  - j_wheels -> vehicle
  - j_wheels -> road
