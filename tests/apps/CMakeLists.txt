# The apps as students run them: every app and its reference build from the command line (also
# under the ASan/UBSan build, which proves they run without undefined behaviour), the real window
# under Xvfb, and the handout images. (That every public test fails on the stubs and passes on the
# reference is tests/grader/cli's "selftest" test: the public tests are grader test files.)
# Labels: "apps" on all; "window" on the tests that need an X server and Qt (run_tests.sh leaves
# those out of the sanitizer build).

set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.sh)

# kit_app_tests(<app> <name it renders under> [extra args for a picture...])
function(kit_app_tests app name)
  set(bin $<TARGET_FILE:${app}>)
  add_test(NAME apps.${app}.help COMMAND bash ${expect} --stdout "Usage:" -- ${bin} --help)
  add_test(NAME apps.${app}.headless_writes_its_png
           COMMAND bash ${expect} --set RST_HEADLESS=1 --png ${name}.png --only ${name}.png -- ${bin})
  add_test(NAME apps.${app}.writes_the_named_png
           COMMAND bash ${expect} --set RST_HEADLESS=1 --png out.png --only out.png -- ${bin} out.png)
  add_test(NAME apps.${app}.bad_output_path_is_an_error
           COMMAND bash ${expect} --set RST_HEADLESS=1 --fails --stderr "/nonexistent/dir/x.png" --
                   ${bin} /nonexistent/dir/x.png)
  set_tests_properties(apps.${app}.help apps.${app}.headless_writes_its_png apps.${app}.writes_the_named_png
                       apps.${app}.bad_output_path_is_an_error PROPERTIES LABELS "apps")
endfunction()

# The course's command line for the apps that have a window: with no display they write <name>.png
# and say so; -r 20 out.png renders rotated.
function(kit_window_app_tests app name)
  set(bin $<TARGET_FILE:${app}>)
  add_test(NAME apps.${app}.no_display_writes_its_png_and_says_so
           COMMAND bash ${expect} --unset DISPLAY --unset WAYLAND_DISPLAY --unset RST_HEADLESS
                   --stdout "${name}\\.png" --png ${name}.png --only ${name}.png -- ${bin})
  add_test(NAME apps.${app}.rotated_writes_out_png
           COMMAND bash ${expect} --set RST_HEADLESS=1 --png out.png --only out.png -- ${bin} -r 20 out.png)
  set_tests_properties(apps.${app}.no_display_writes_its_png_and_says_so apps.${app}.rotated_writes_out_png
                       PROPERTIES LABELS "apps")
endfunction()

# The references must draw something (an all-black picture means the pipeline broke).
function(kit_reference_draws app name)
  add_test(NAME apps.${app}.draws_${name}
           COMMAND bash ${expect} --set RST_HEADLESS=1 --drawn ${name}.png -- $<TARGET_FILE:${app}> ${ARGN}
                   ${name}.png)
  set_tests_properties(apps.${app}.draws_${name} PROPERTIES LABELS "apps")
endfunction()

foreach(variant "" _reference)
  if(TARGET a0${variant})
    kit_app_tests(a0${variant} a0)
  endif()
  if(TARGET a1${variant})
    kit_app_tests(a1${variant} a1)
    kit_window_app_tests(a1${variant} a1)
  endif()
  if(TARGET a2${variant})
    kit_app_tests(a2${variant} a2)
    kit_window_app_tests(a2${variant} a2)
    add_test(NAME apps.a2${variant}.msaa_writes_out_png
             COMMAND bash ${expect} --set RST_HEADLESS=1 --png out.png --only out.png -- $<TARGET_FILE:a2${variant}>
                     --msaa out.png)
    set_tests_properties(apps.a2${variant}.msaa_writes_out_png PROPERTIES LABELS "apps")
  endif()
  if(TARGET a3${variant})
    kit_app_tests(a3${variant} a3_texture)
    kit_window_app_tests(a3${variant} a3_texture)
  endif()
endforeach()
if(TARGET a0_reference)
  kit_reference_draws(a0_reference a0)
endif()
if(TARGET a1_reference)
  kit_reference_draws(a1_reference a1)
  kit_reference_draws(a1_reference a1_r20 -r 20)
endif()
if(TARGET a2_reference)
  kit_reference_draws(a2_reference a2)
  kit_reference_draws(a2_reference a2_msaa --msaa)
endif()
if(TARGET a3_reference)
  kit_reference_draws(a3_reference a3_texture texture)
  # The same shaders on a 96 x 96 scene with a floor cut by the near plane: a few seconds under
  # the sanitizers, where one 700 x 700 frame of the A3 reference takes 13 to 47 s.
  foreach(mode texture bump displacement)
    kit_reference_draws(a3_reference a3_small_${mode} --scene ${CMAKE_CURRENT_SOURCE_DIR}/a3_small_scene.json ${mode})
  endforeach()
  # no_asan: the reference's 700 x 700 frames (above); the sanitizer build runs the small scene.
  foreach(test headless_writes_its_png writes_the_named_png bad_output_path_is_an_error
               no_display_writes_its_png_and_says_so rotated_writes_out_png draws_a3_texture)
    set_tests_properties(apps.a3_reference.${test} PROPERTIES LABELS "apps;no_asan")
  endforeach()
endif()

# The real window under a private Xvfb: keys a, d, Escape.
foreach(app a1 a2)
  if(TARGET ${app}_reference)
    add_test(NAME apps.${app}_reference.window_keys_and_escape
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:${app}_reference> ${app})
    set_tests_properties(apps.${app}_reference.window_keys_and_escape PROPERTIES LABELS "apps;window" TIMEOUT 180)
  endif()
endforeach()
if(TARGET a3_reference)
  add_test(NAME apps.a3_reference.window_keys_and_escape
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:a3_reference> a3_texture)
  set_tests_properties(apps.a3_reference.window_keys_and_escape PROPERTIES LABELS "apps;window" TIMEOUT 180)
endif()

# The handouts' pictures are what the reference apps draw today.
if(TARGET a1_reference AND TARGET a2_reference AND TARGET a3_reference)
  add_test(NAME apps.handout_images_up_to_date
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handout_images_up_to_date.sh $<TARGET_FILE_DIR:a1_reference>
                   ${PROJECT_SOURCE_DIR})
  # no_asan: the five A3 images take minutes under the sanitizers; the Release build checks them.
  set_tests_properties(apps.handout_images_up_to_date PROPERTIES LABELS "apps;no_asan")
endif()

# The assignment list is written once (the folders of assignments/, KIT_ASSIGNMENTS) and derived
# everywhere else: setup.sh, the tests' CMake and C++.
get_property(kit_assignments GLOBAL PROPERTY KIT_ASSIGNMENTS)
list(JOIN kit_assignments " " kit_assignments)
add_test(NAME apps.assignment_list_in_one_place
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/assignment_list_in_one_place.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:grader> "${kit_assignments}")
set_tests_properties(apps.assignment_list_in_one_place PROPERTIES LABELS "apps" FAIL_REGULAR_EXPRESSION "FAILED")
