# Unit tests of the match module (no renderer needed except match_test).
sb_add_test(match_unit_test
  SOURCES latency_queue_test.cc metrics_test.cc runner_test.cc
  LIBS sb::match LABELS match)
sb_add_test(match_loop_test SOURCES match_test.cc LIBS sb::match sb::io sb::report LABELS match)

# Scenario regression tests, run through the CLI as a user would, over each file's
# `seeds:` and with the invariants checked every frame (wheel limits among them).
# scenario.<name>.<controller>; a file whose expect_fail_with names checks for the
# controller passes only when exactly those fail (checked by `soccerbench scenario`).
set(SB_SCENARIOS_BOTH
  static_shot_right static_shot_left static_shot_wing rolling_intercept facing_away
  turn_in_place wall_bounce shot_around_goalkeeper goalkeeper_save ball_in_corner
  extra_latency truth_noise zero_latency fault_drop_bursts fault_battery_out
  fault_robot_removed fault_occlusion fault_wheel_slip fault_latency_spikes)
# Vision-mode scenarios need the camera.
if(SB_WITH_OSMESA)
  list(APPEND SB_SCENARIOS_BOTH
    vision_static_shot vision_heavy_noise vision_dropped_frames vision_tilted_camera
    vision_drop_bursts vision_occlusion vision_light_step vision_camera_bump vision_color_drift)
endif()
set(SB_SCENARIOS_ONE kickoff free_ball robots_colliding head_on_goto)
foreach(name ${SB_SCENARIOS_BOTH})
  foreach(c fuzzy proportional)
    add_test(NAME scenario.${name}.${c}
             COMMAND soccerbench scenario ${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml --controller ${c}
                     --check-invariants)
    set_tests_properties(scenario.${name}.${c} PROPERTIES LABELS "match;scenario" TIMEOUT 120)
  endforeach()
endforeach()
foreach(name ${SB_SCENARIOS_ONE})
  add_test(NAME scenario.${name}.fuzzy
           COMMAND soccerbench scenario ${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml --controller fuzzy
                   --check-invariants)
  set_tests_properties(scenario.${name}.fuzzy PROPERTIES LABELS "match;scenario" TIMEOUT 120)
endforeach()

add_test(NAME match.determinism.truth
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:soccerbench> truth 20)
add_test(NAME match.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:soccerbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(match.determinism.truth match.cli PROPERTIES LABELS "match" TIMEOUT 180)
if(SB_WITH_OSMESA)
  add_test(NAME match.determinism.vision
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:soccerbench> vision 5)
  set_tests_properties(match.determinism.vision PROPERTIES LABELS "match" TIMEOUT 180)
endif()
# Built without the camera, vision mode is refused by name (and truth mode runs: the rest).
if(NOT SB_WITH_OSMESA)
  add_test(NAME match.nogl.vision_refused COMMAND soccerbench match --duration 1)
  set_tests_properties(match.nogl.vision_refused PROPERTIES LABELS "match"
                       PASS_REGULAR_EXPRESSION "built without OSMesa.*use --mode truth")
endif()

# Every pattern file through the loop against ground truth (needs the camera).
if(SB_WITH_OSMESA)
  sb_add_test(match_pattern_test SOURCES pattern_test.cc
    LIBS sb::match sb::io sb::camera sb::vision LABELS "match;vision")
endif()

# Injected faults against independent truth (vision cases only with the camera).
sb_add_test(match_faults_test SOURCES faults_test.cc LIBS sb::match sb::io LABELS match)
