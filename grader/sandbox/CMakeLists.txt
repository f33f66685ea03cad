# grader_sandbox: untrusted programs run in bubblewrap (or bare rlimits) with Landlock, a seccomp
# filter and a cgroup; one driver run and a batch of them, whose runner (runner.cpp,
# build/bin/grader_runner) runs inside the sandbox and which the grader finds beside itself.
add_library(grader_sandbox STATIC
  batch_plan.cpp
  cgroup.cpp
  driver_batch.cpp
  driver_run.cpp
  landlock.cpp
  output_folder.cpp
  process.cpp
  sandbox.cpp
  seccomp_filter.cpp)
target_link_libraries(grader_sandbox PUBLIC grader_common)

add_executable(grader_runner runner.cpp)
target_link_libraries(grader_runner PRIVATE grader_sandbox)
