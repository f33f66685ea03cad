# The scene pipeline (label "effects", docs/students/effects.md): counters against hand-computed values,
# buffers and attributes only for the effects called for, painter against depth test, warnings.
add_executable(effects_tests effects_counters_tests.cpp effects_image_tests.cpp scene_warnings_tests.cpp
                             texture_sampling_tests.cpp)
target_link_libraries(effects_tests PRIVATE kit_effects kit_catch_main)
target_compile_definitions(effects_tests PRIVATE KIT_SCENES_DIR="${KIT_ROOT}/scenes")
kit_catch_tests(effects_tests PREFIX "effects/" LABELS effects)

# a2 --scene names the effects of the scene it does not draw.
if(TARGET a2_reference)
  add_test(NAME effects.a2_reference.scene_names_the_effects_it_ignores
           COMMAND bash ${KIT_ROOT}/tests/apps/expect_run.sh --set RST_HEADLESS=1
                   --stderr "a2: ignores effects\\.shading: phong is not drawn \\(drawn: none\\)" --png out.png --
                   $<TARGET_FILE:a2_reference> --scene ${KIT_ROOT}/scenes/lit_sphere_phong.json out.png)
  set_tests_properties(effects.a2_reference.scene_names_the_effects_it_ignores PROPERTIES LABELS "effects;apps")
endif()

# render_scene writes the PNG, prints the scene's warnings and, with --counters, the counters.
add_test(NAME effects.render_scene.warns_and_counts
         COMMAND bash ${KIT_ROOT}/tests/apps/expect_run.sh --stdout "depth_buffer_bytes: 0"
                 --stderr "warning: effects\\.visibility: .*depth_test" --drawn out.png --
                 $<TARGET_FILE:render_scene> ${KIT_ROOT}/scenes/painter_cycle.json out.png --counters)
set_tests_properties(effects.render_scene.warns_and_counts PROPERTIES LABELS "effects")
