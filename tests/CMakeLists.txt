# The project's own tests (instructor repository only): framework, reference solutions, apps and
# scripts. Each folder registers its CTest tests.
#
# The sanitizer build (KIT_SANITIZE, run_tests.sh's second run) configures only what the
# sanitizers can find something in: the framework, the reference's task code, the exact core and
# the pipeline's hard cases, the scene loader, and the grader (loaders, metrics, evaluation,
# intake, the sandbox and a few whole gradings). The apps, the student kit, the scene pipeline's
# effects and the accuracy report are tested in the Release build only: their code is the
# framework's, already under the sanitizers here, or what they check does not depend on the build.
include(catch_tests.cmake)
set(kit_test_areas framework reference robustness scene grader)
if(NOT KIT_SANITIZE)
  list(APPEND kit_test_areas apps kit effects accuracy docs)
endif()
foreach(area IN LISTS kit_test_areas)
  add_subdirectory(${area})
endforeach()
