find_package(nlohmann_json 3 REQUIRED)
lvtraj_add_test(test_deck deck_test.cpp)
target_link_libraries(test_deck PRIVATE nlohmann_json::nlohmann_json)

# The `lvtraj` command on every deck (each flies its steering's start values to the end); VLS-1's events at the paper's Table 3 parameters (reading (b): 22.5 km at
# the 1st burnout, 498.5 km at injection, docs/paper.md "Which data reading matches the paper"), and a bad --set
# refused with exit code 1.
if(TARGET lvtraj_command)
  foreach(deck vls1 ariane5 vls_alfa gto_demo ariane5_sso ariane5_51deg vls1_linear_tangent)
    add_test(NAME lvtraj_fly_${deck} COMMAND lvtraj_command fly ${PROJECT_SOURCE_DIR}/examples/missions/${deck}.json)
    set_tests_properties(lvtraj_fly_${deck} PROPERTIES PASS_REGULAR_EXPRESSION "status: ok")
  endforeach()
  set_tests_properties(lvtraj_fly_vls1 PROPERTIES
    PASS_REGULAR_EXPRESSION "62.826  burnout          stage1             22.525.*605.436  injection                          498.548")
  add_test(NAME lvtraj_fly_bad_set COMMAND lvtraj_command fly ${PROJECT_SOURCE_DIR}/examples/missions/vls1.json
           --set stage2.propellant_kg=abc)
  set_tests_properties(lvtraj_fly_bad_set PROPERTIES WILL_FAIL TRUE)
  add_test(NAME lvtraj_fly_bad_set_message COMMAND lvtraj_command fly ${PROJECT_SOURCE_DIR}/examples/missions/vls1.json
           --set stage2.propellant_kg=abc)
  set_tests_properties(lvtraj_fly_bad_set_message PROPERTIES
    PASS_REGULAR_EXPRESSION "vehicle.stages\\[1\\].propellant_kg must be a finite decimal number, got \"abc\"")
endif()

# `lvtraj optimise` on the paper decks gives the dedicated examples' optima (docs/paper.md: VLS-1 271.55 kg, coast
# 324.01 s, reading (b); Ariane 5 18 379.5 kg with the knot at booster separation; VLS-Alfa by the hybrid method:
# direct 163.37 kg, margin 0.216 kg, modes (i) 163.60 and (ii) 163.59 kg, as examples/vls_alfa prints them); a shape
# not supported yet is refused by its JSON path. The PI step control moved two last digits: VLS-1's beta1 74.21
# -> 74.22 deg (74.2123 -> 74.2207 along the flat (beta, coast) ridge, payload equal to 6e-6 kg; an earlier build
# of main gave 74.22 too at rtol 1e-11 and 1e-12) and VLS-Alfa's margin 0.217 -> 0.216 kg.
if(TARGET lvtraj_command)
  set(_missions ${PROJECT_SOURCE_DIR}/examples/missions)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/optimise_out)
  add_test(NAME lvtraj_optimise_vls1 COMMAND lvtraj_command optimise ${_missions}/vls1.json --out ${_out}/vls1)
  set_tests_properties(lvtraj_optimise_vls1 PROPERTIES
    PASS_REGULAR_EXPRESSION "direct +271\\.55 +324\\.01 +74\\.22 +36\\.72 +52\\.46 \\| converged")
  # the deck vehicle's trade factors (mission/trade_factors.hpp on the sequence: its stages by name) are the type
  # list's, docs/mission.md "Trade factors", to their printed digits
  add_test(NAME lvtraj_optimise_vls1_trade_factors COMMAND lvtraj_command optimise ${_missions}/vls1.json --out ${_out}/vls1_tf --no-plots)
  set_tests_properties(lvtraj_optimise_vls1_trade_factors PROPERTIES PASS_REGULAR_EXPRESSION
    "stage1 +-0\\.0153 +2\\.44[0-9] +0\\.0116 +9\\.7[0-9]*e-05.*stage2 +-0\\.0515 +1\\.52[0-9] +0\\.0224 +1\\.67[0-9]*e-04.*stage3 +-0\\.20[0-9]* +2\\.35[0-9] +0\\.0357 .*stage4 +-1\\.0000 +2\\.0[0-9]* +0\\.22[0-9]* +-1\\.8[0-9]*e-05")
  add_test(NAME lvtraj_optimise_ariane5 COMMAND lvtraj_command optimise ${_missions}/ariane5.json --out ${_out}/ariane5)
  set_tests_properties(lvtraj_optimise_ariane5 PROPERTIES PASS_REGULAR_EXPRESSION "direct +18379\\.4[0-9] .*\\| converged")
  add_test(NAME lvtraj_optimise_vls_alfa COMMAND lvtraj_command optimise ${_missions}/vls_alfa.json --out ${_out}/vls_alfa)
  set_tests_properties(lvtraj_optimise_vls_alfa PROPERTIES PASS_REGULAR_EXPRESSION
    "direct +163\\.37 .*hybrid +163\\.59 \\| mode \\(i\\): margin 0\\.216 kg at the direct payload, zero-margin payload 163\\.60 kg \\(converged\\) \\| mode \\(ii\\): payload 163\\.59 kg \\(converged\\)")
  # "direct then polish": the hybrid method's polish from the direct optimum, without the swarm: the same figures
  add_test(NAME lvtraj_optimise_vls_alfa_direct_then_polish COMMAND lvtraj_command optimise ${_missions}/vls_alfa.json
           --out ${_out}/vls_alfa_dtp --no-plots --set mission.solver.method=direct_then_polish)
  set_tests_properties(lvtraj_optimise_vls_alfa_direct_then_polish PROPERTIES PASS_REGULAR_EXPRESSION
    "direct +163\\.37 .*polish +163\\.59 \\| mode \\(i\\): margin 0\\.216 kg at the direct payload, zero-margin payload 163\\.60 kg \\(converged\\) \\| mode \\(ii\\): payload 163\\.59 kg \\(converged\\)")
  add_test(NAME lvtraj_optimise_unsupported COMMAND lvtraj_command optimise ${_missions}/vls1.json
           --out ${_out}/unsupported --set mission.steering.knot=first_stage_end --set mission.solver.method=hybrid)
  set_tests_properties(lvtraj_optimise_unsupported PROPERTIES PASS_REGULAR_EXPRESSION
    "mission.steering.knot = \"first_stage_end\": must be \"first_burnout\" with method hybrid \\(lvtraj optimise supports")
  # the knot at the first stage's end (Ariane 5: the core's burnout, the boosters long gone): the ariane5 example's
  # 17 418.8 kg (docs/paper.md, its Ariane 5 table) from the example's start for that knot
  add_test(NAME lvtraj_optimise_ariane5_core_burnout_knot COMMAND lvtraj_command optimise ${_missions}/ariane5.json
           --out ${_out}/ariane5_core_burnout --no-plots --set mission.steering.knot=first_stage_end
           --set mission.variables.payload_kg.start=15000 --set mission.steering.beta_deg.start[0]=100
           --set mission.steering.beta_deg.start[1]=20 --set mission.steering.beta_deg.start[2]=-20)
  set_tests_properties(lvtraj_optimise_ariane5_core_burnout_knot PROPERTIES PASS_REGULAR_EXPRESSION
    "direct +17418\\.[78][0-9] .*\\| converged")
endif()

# `lvtraj optimise` writes the JSON summary, the trajectory CSV (io::trajectory_csv_header) and the four figures, the
# JSON payload being the table's 271.55 kg to its printed digits; a bad deck (a negative mass, a shape not
# supported, a file that is not JSON) exits non-zero and creates nothing (optimise_outputs.cmake).
if(TARGET lvtraj_command)
  set(_check ${CMAKE_CURRENT_SOURCE_DIR}/optimise_outputs.cmake)
  add_test(NAME lvtraj_optimise_outputs COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/vls1.json -DOUT=${_out}/outputs -DMODE=good -DEXPECT_PAYLOAD=271.55 -P ${_check})
  add_test(NAME lvtraj_optimise_bad_mass_writes_nothing COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/vls1.json -DOUT=${_out}/bad_mass -DMODE=bad -DSET=stage1.dry_mass_kg=-3 -P ${_check})
  add_test(NAME lvtraj_optimise_bad_shape_writes_nothing COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/vls1.json -DOUT=${_out}/bad_shape -DMODE=bad -DSET=mission.objective=minimum_time -P ${_check})
  add_test(NAME lvtraj_optimise_not_json_writes_nothing COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_check} -DOUT=${_out}/not_json -DMODE=bad -P ${_check})
endif()

# `lvtraj sweep`: 3 points of VLS-1's stage-2 propellant around the deck's 7140 kg (its burn time fixed); the middle
# point is the plain optimise figure (271.55 kg, the same deck through the same solve()), and the payload strictly
# increases with the propellant load: at a fixed burn time more propellant is both more thrust (less gravity loss)
# and a larger stage-2 mass ratio, whose Delta-v gain outweighs what the extra mass costs stage 1 (sweep_check.cmake).
# Two parameters draw a heat map; a malformed a:b:n is refused by name before any output.
if(TARGET lvtraj_command)
  add_test(NAME lvtraj_sweep_vls1 COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/vls1.json -DOUT=${_out}/sweep -DVARY=stage2.propellant_kg=6140:8140:3 -DMIDDLE=7140
           -DEXPECT_MIDDLE=271.55 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_check.cmake)
  add_test(NAME lvtraj_sweep_two COMMAND lvtraj_command sweep ${_missions}/vls1.json --out ${_out}/sweep_two
           --vary stage2.propellant_kg=6140:8140:2 --vary stage3.propellant_kg=4000:4500:2)
  set_tests_properties(lvtraj_sweep_two PROPERTIES PASS_REGULAR_EXPRESSION "4 point\\(s\\) in .* and vls1_sweep.png")
  add_test(NAME lvtraj_sweep_bad_count COMMAND lvtraj_command sweep ${_missions}/vls1.json --out ${_out}/sweep_bad
           --vary stage2.propellant_kg=5000:9000:x)
  set_tests_properties(lvtraj_sweep_bad_count PROPERTIES PASS_REGULAR_EXPRESSION
    "--vary stage2.propellant_kg=5000:9000:x: the number of points n must be an integer in \\[2, 10000\\], got \"x\"")
  add_test(NAME lvtraj_sweep_bad_range COMMAND lvtraj_command sweep ${_missions}/vls1.json --out ${_out}/sweep_bad
           --vary stage2.propellant_kg=5000:abc:3)
  set_tests_properties(lvtraj_sweep_bad_range PROPERTIES PASS_REGULAR_EXPRESSION
    "--vary stage2.propellant_kg=5000:abc:3: the last value b must be a finite decimal number, got \"abc\"")
  add_test(NAME lvtraj_sweep_bad_point COMMAND lvtraj_command sweep ${_missions}/vls1.json --out ${_out}/sweep_bad
           --vary stage2.propellant_kg=-100:100:3)
  set_tests_properties(lvtraj_sweep_bad_point PROPERTIES PASS_REGULAR_EXPRESSION
    "vehicle.stages\\[1\\].propellant_kg = -100: must be > 0 \\(at the sweep point stage2.propellant_kg = -100\\)")
endif()

# The table-steered shapes on the decks of missions beyond the paper (docs/deck.md "What the shipped decks give"): each
# optimises to its measured figure and injects into its orbit (optimise_figures.cmake: JSON values within bounds).
# Measured: the GTO demonstrator's final mass 6790.44 kg (margin 1290.44 kg) to 250 x 35786 km, 6 deg, RAAN 200 deg,
# argument of perigee 130 deg; Ariane 5 to the 800 km, 98.603 deg sun-synchronous orbit 6424.29 kg; to 260 km, 51.6 deg
# 16076.05 kg. The two Ariane 5 solves ended `stalled` at the flights' noise floor under odeint's step control
# (restarted from their end they stalled at once, at the same payload to 0.01 kg); they now converge, to the same
# figures.
# Tolerances: the figures move with the flights' integration noise by ~0.01 kg (the solver's noise floor on the
# payload, mission/solve.hpp) and with where the solver stops within its 1e-4 optimality tolerance; +-1 kg is a
# hundred times that, far below any change of the physics (a 10 kg dry mass moves them by ~10 kg). The orbits are
# the residuals' (constraint tolerance 1e-5 of 1 km / 10 m/s scales): 10 m of perigee and apogee on a circle, 1 km
# on the transfer orbit's 35 786 km apogee (1e-3 m/s of residual is ~30 m of apogee), 0.01 deg of inclination.
if(TARGET lvtraj_command)
  set(_figures ${CMAKE_CURRENT_SOURCE_DIR}/optimise_figures.cmake)
  # (cmake reads -D only before -P: the checks were once passed after it and silently ignored)
  # lvtraj_optimise_<name>: the deck with the --set assignments (a list; "" for none) gives the figures `checks`
  function(lvtraj_optimise_figures_with name deck assignments checks)
    add_test(NAME lvtraj_optimise_${name} COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
             -DDECK=${_missions}/${deck}.json -DOUT=${_out}/${name} "-DSET=${assignments}" "-DCHECKS=${checks}" -P ${_figures})
    set_tests_properties(lvtraj_optimise_${name} PROPERTIES TIMEOUT 600)
  endfunction()
  function(lvtraj_optimise_figures deck checks)
    lvtraj_optimise_figures_with(${deck} ${deck} "" "${checks}")
  endfunction()
  lvtraj_optimise_figures(gto_demo "final_mass_kg:6789.44:6791.44;margin_kg:1289.44:1291.44;\
injected_orbit.perigee_altitude_km:249.99:250.01;injected_orbit.apogee_altitude_km:35785:35787;\
injected_orbit.inclination_deg:5.99:6.01;injected_orbit.raan_deg:199.99:200.01;injected_orbit.argument_of_perigee_deg:129.99:130.01")
  lvtraj_optimise_figures(ariane5_sso "payload_kg:6423.29:6425.29;injected_orbit.perigee_altitude_km:799.99:800.01;\
injected_orbit.apogee_altitude_km:799.99:800.01;injected_orbit.inclination_deg:98.593:98.613")
  lvtraj_optimise_figures(ariane5_51deg "payload_kg:16075.05:16077.05;injected_orbit.perigee_altitude_km:259.99:260.01;\
injected_orbit.apogee_altitude_km:259.99:260.01;injected_orbit.inclination_deg:51.59:51.61")
  # A steering per phase (apps/lvtraj/phased.cpp): VLS-1's deck with the paper's polynomial pitch up to the end of
  # the coast and the linear tangent law in stage 4 (examples/missions/vls1_linear_tangent.json). Measured 271.79 kg,
  # coast 314.12 s, 26 iterations. Physics: at least the polynomial pitch's 271.55 kg (the vacuum law in the last
  # burn, the lower pitch re-optimised with it). It is 0.10 kg above the hybrid method's 271.69 kg, which is no bound
  # here: the hybrid method holds the direct optimum's lower flight (beta 74.22, 36.72, 52.46 deg up to the coast) and
  # optimises only the vacuum part; this problem re-shapes the lower pitch too (beta 72.80, 35.78, 35.62 deg, a coast
  # 10 s shorter). Given the hybrid method's lower flight (the next test) the linear tangent stays below the
  # costate-free law. Tolerances: 0.1 kg above the measured figure, ten times the solver's payload noise (as the
  # elliptic target's below); 10 m of the circle (the residuals' constraint tolerance).
  lvtraj_optimise_figures(vls1_linear_tangent "payload_kg:271.55:271.89;injected_orbit.perigee_altitude_km:499.99:500.01;\
injected_orbit.apogee_altitude_km:499.99:500.01")
  # The hybrid method's lower flight: the pitch's t_bf at the final burnout (last_knot) and beta1..3 held at the
  # direct optimum (vls1.json: 74.2207, 36.7167, 52.4596 deg, the printed digits of the JSON summary: 5e-5 deg moves
  # the payload by far less than its noise), so only the coast and the linear tangent are free, as the hybrid method
  # frees the coast and the costate-free law (its t_bf moves with the coast, by -4.6 s at the optimum: the same lower
  # flight to that). Measured 271.67 kg: between the polynomial pitch's 271.55 kg and the costate-free optimum's
  # 271.69 kg (the linear tangent is the flat-Earth optimum, the costate-free law the round Earth's); upper bound
  # 271.69 + 0.01 kg, the solver's payload noise (mission/solve.hpp).
  set(_hybrid_lower mission.steering.phases[0].last_knot=final_burnout)
  foreach(bound start min max)
    list(APPEND _hybrid_lower mission.steering.phases[0].beta_deg.${bound}=[74.2207,36.7167,52.4596])
  endforeach()
  lvtraj_optimise_figures_with(vls1_linear_tangent_hybrid_lower vls1_linear_tangent "${_hybrid_lower}"
    "payload_kg:271.55:271.70;injected_orbit.perigee_altitude_km:499.99:500.01")
  # With q <= 66 kPa (as vls1_max_q below: the shape carries the four path slots): measured 267.50 kg, 0.60 kg more
  # than the polynomial pitch's 266.90 kg under the same limit, the peak on it; tolerances as vls1_max_q's.
  lvtraj_optimise_figures_with(vls1_linear_tangent_max_q vls1_linear_tangent "mission.path_constraints={\"dynamic_pressure_Pa\": 66000}"
    "payload_kg:267.40:267.60;path_constraints.dynamic_pressure_Pa.peak:65934:66000.066;\
path_constraints.dynamic_pressure_Pa.multiplier:1:10000;injected_orbit.perigee_altitude_km:499.99:500.01")
  # ... and `sweep` solves it at every point: over stage 4's propellant, 267.31, 271.79 (the deck's 820 kg: the figure
  # above, to its printed digits) and 276.15 kg
  add_test(NAME lvtraj_sweep_vls1_linear_tangent COMMAND lvtraj_command sweep ${_missions}/vls1_linear_tangent.json
           --out ${_out}/sweep_linear_tangent --no-plots --vary stage4.propellant_kg=800:840:3)
  set_tests_properties(lvtraj_sweep_vls1_linear_tangent PROPERTIES PASS_REGULAR_EXPRESSION
    "820 +271\\.79 +converged.*3 point\\(s\\) in")
  # An elliptic target on the direct method's shape (apps/lvtraj/elliptic.cpp): VLS-1's deck to 300 x 800 km,
  # injected at perigee. Measured 307.15 kg (35.6 kg more than the 500 km circle: a lower injection, the apogee raised
  # by the injection speed), 15 iterations, as measured with the type-list vehicle (307.15 kg). Tolerances
  # as for the path constraints below (0.1 kg: ten times the payload noise); 10 m of perigee and apogee: the
  # residuals' constraint tolerance (1e-5 of 1 km / 10 m/s; 1e-4 m/s of speed at perigee is ~0.4 m of apogee).
  lvtraj_optimise_figures_with(vls1_elliptic vls1 "mission.target={\"type\": \"elliptic\", \"perigee_altitude_km\": 300, \"apogee_altitude_km\": 800}"
    "payload_kg:307.05:307.25;injected_orbit.perigee_altitude_km:299.99:300.01;\
injected_orbit.apogee_altitude_km:799.99:800.01")
  add_test(NAME lvtraj_optimise_elliptic_hybrid COMMAND lvtraj_command optimise ${_missions}/vls_alfa.json --out ${_out}/unsupported
           --set "mission.target={\"type\": \"elliptic\", \"perigee_altitude_km\": 300, \"apogee_altitude_km\": 800}")
  set_tests_properties(lvtraj_optimise_elliptic_hybrid PROPERTIES PASS_REGULAR_EXPRESSION
    "mission.target.type = \"elliptic\": must be \"circular\" with method hybrid \\(lvtraj optimise supports")
  add_test(NAME lvtraj_optimise_elliptic_path COMMAND lvtraj_command optimise ${_missions}/vls1.json --out ${_out}/unsupported
           --set "mission.target={\"type\": \"elliptic\", \"perigee_altitude_km\": 300, \"apogee_altitude_km\": 800}"
           --set "mission.path_constraints={\"dynamic_pressure_Pa\": 66000}")
  set_tests_properties(lvtraj_optimise_elliptic_path PROPERTIES PASS_REGULAR_EXPRESSION
    "mission.target.type = \"elliptic\": must be \"circular\" with path_constraints \\(lvtraj optimise supports")
  add_test(NAME lvtraj_optimise_elliptic_free COMMAND lvtraj_command optimise ${_missions}/vls1.json --out ${_out}/unsupported
           --set "mission.target={\"type\": \"elliptic\", \"perigee_altitude_km\": 300, \"apogee_altitude_km\": 800, \"injection\": \"free\"}")
  set_tests_properties(lvtraj_optimise_elliptic_free PROPERTIES PASS_REGULAR_EXPRESSION
    "mission.target = \"elliptic\": must be a circular target, or an elliptic one injected at_perigee")
  # Path constraints (apps/lvtraj/path.cpp): VLS-1's deck with q <= 66 kPa, 92 % of its free optimum's 71.8 kPa and
  # above the 62.3 kPa the polynomial pitch can reach (docs/mission.md "Path constraints"), and a heat-flux limit 20
  # times its peak. Measured: 266.90 kg (4.65 kg less than without the limit), q on the limit with multiplier 134 kg,
  # the heat flux inactive (multiplier 0). Tolerances: 0.1 kg is ten times the solver's payload noise
  # (mission/solve.hpp) and far below the limit's cost; the peak must sit on the limit (within 0.1 %: active) and hold
  # it to 1e-6 (the inequality tolerance is 1e-8 of the limit).
  lvtraj_optimise_figures_with(vls1_max_q vls1 "mission.path_constraints={\"dynamic_pressure_Pa\": 66000, \"heat_flux_W_m2\": 1e9}"
    "payload_kg:266.80:267.00;path_constraints.dynamic_pressure_Pa.peak:65934:66000.066;\
path_constraints.dynamic_pressure_Pa.multiplier:1:10000;path_constraints.heat_flux_W_m2.multiplier:0:0;\
injected_orbit.perigee_altitude_km:499.99:500.01;injected_orbit.apogee_altitude_km:499.99:500.01")
  # The same on a table shape (its problem always carries the four slots; unlimited, the flights track no peaks; the
  # solver then sees four inequalities at -1, and the three figures above, their iterations and evaluations were
  # measured unchanged): Ariane 5 to 260 km, 51.6 deg with q <= 30 kPa (86 % of its free 34.97 kPa).
  # Measured 15979.31 kg, 96.74 kg less, multiplier 1360 kg; tolerances as above (1 kg: the table decks' noise,
  # above).
  lvtraj_optimise_figures_with(ariane5_51deg_max_q ariane5_51deg "mission.path_constraints={\"dynamic_pressure_Pa\": 30000}"
    "payload_kg:15978.31:15980.31;path_constraints.dynamic_pressure_Pa.peak:29970:30000.03;\
path_constraints.dynamic_pressure_Pa.multiplier:1:100000;injected_orbit.inclination_deg:51.59:51.61")
  # The new shapes' limits, refused by JSON path before any flight or output (the deck itself parses).
  set(_supports "\\(lvtraj optimise supports four shapes")
  function(lvtraj_optimise_refused name deck assignment expected)
    add_test(NAME lvtraj_optimise_${name} COMMAND lvtraj_command optimise ${_missions}/${deck}.json --out ${_out}/unsupported
             "--set=${assignment}")
    set_tests_properties(lvtraj_optimise_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  endfunction()
  lvtraj_optimise_refused(table_hybrid gto_demo mission.solver.method=hybrid
    "mission.solver.method = \"hybrid\": must be \"direct\" with steering angle_table ${_supports}")
  lvtraj_optimise_refused(table_objective gto_demo mission.objective=minimum_time
    "mission.objective = \"minimum_time\": must be \"maximum_final_mass\" with steering angle_table ${_supports}")
  lvtraj_optimise_refused(table_payload_variable gto_demo "mission.variables.payload_kg={\"start\": 3000, \"min\": 0, \"max\": 5000}"
    "mission.variables = {}: must be only launch_delay_s and final_burn with steering angle_table")
  lvtraj_optimise_refused(plane_objective ariane5_51deg mission.objective=maximum_final_mass
    "mission.objective = \"maximum_final_mass\": must be \"maximum_payload\" with steering inertial_plane_table ${_supports}")
  lvtraj_optimise_refused(plane_cutoff ariane5_51deg "mission.variables.final_burn={\"min_fraction\": 0.8}"
    "mission.variables = {}: must be only payload_kg with steering inertial_plane_table")
  lvtraj_optimise_refused(hybrid_path_constraint vls_alfa "mission.path_constraints={\"dynamic_pressure_Pa\": 40000}"
    "mission.path_constraints = {}: must be absent with method hybrid ${_supports}")
  lvtraj_optimise_refused(polynomial_inclined vls1 mission.target.inclination_deg=30
    "mission.target = \"circular\": must be a circular target, or an elliptic one injected at_perigee, without inclination_deg with steering polynomial_pitch")
  lvtraj_optimise_refused(phases_hybrid vls1_linear_tangent mission.solver.method=hybrid
    "mission.solver.method = \"hybrid\": must be \"direct\" with steering phases ${_supports}")
  lvtraj_optimise_refused(phases_inclined vls1_linear_tangent mission.target.inclination_deg=30
    "mission.target = \"circular\": must be a circular target without inclination_deg with steering phases ${_supports}")
  # checked on the deck's vehicle before any output: the pitch's knot after the vertical rise, and a linear tangent
  # that would leave the polynomial pitch one sub-phase (VLS-1's stage2)
  lvtraj_optimise_refused(phases_one_sub_phase vls1_linear_tangent "mission.steering.phases[1].from_stage=stage2"
    "mission.steering.phases\\[1\\].from_stage = 1: must be a stage that leaves the polynomial pitch two sub-phases or more")
  lvtraj_optimise_refused(phases_vertical_rise vls1_linear_tangent "mission.steering.phases[0].vertical_rise_s=70"
    "mission.steering.phases\\[0\\].vertical_rise_s = 70.0: must be < the pitch program's first knot t_b1 = 62.8")
  lvtraj_optimise_refused(polynomial_vertical_rise vls1 "mission.steering.vertical_rise_s=70"
    "mission.steering.vertical_rise_s = 70.0: must be < the pitch program's first knot t_b1 = 62.8")
  add_test(NAME lvtraj_optimise_phases_writes_nothing COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/vls1_linear_tangent.json -DOUT=${_out}/phases_bad -DMODE=bad
           -DSET=mission.steering.phases[1].from_stage=stage2 -P ${_check})
  add_test(NAME lvtraj_optimise_table_writes_nothing COMMAND ${CMAKE_COMMAND} -DLVTRAJ=$<TARGET_FILE:lvtraj_command>
           -DDECK=${_missions}/gto_demo.json -DOUT=${_out}/table_bad -DMODE=bad -DSET=mission.solver.method=hybrid -P ${_check})
endif()
