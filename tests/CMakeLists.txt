# One Catch2 executable per layer (the Catch2 main is linked, never compiled here), so each layer's tests
# build against that layer alone; MPI tests live in tests/mpi.
include(Catch)

function(mpslab_layer_tests layer library)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target mpslab_${layer}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${library} Catch2::Catch2WithMain GSL::gsl)
  target_compile_definitions(${target} PRIVATE
    MPSLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPSLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_PREFIX "${layer}: ")
endfunction()

mpslab_layer_tests(operators mpslab_operators)
mpslab_layer_tests(linear_solvers mpslab_linear_solvers)
mpslab_layer_tests(methods mpslab_methods)
mpslab_layer_tests(experiments mpslab_experiments)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)
endif()

add_test(NAME "cli: exit codes and messages" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh
         $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: sweeps (run, resume, shards, bad input)" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sweep.sh
         $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: ablation main-effects report on a tiny sweep"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_ablation_report.sh $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})

add_test(NAME "experiments: seed comparison report pipeline"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_seed_comparison_report.sh $<TARGET_FILE:mpslab>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME "experiments: operator_accuracy short study, 2-D and 3-D (orders on the lattice, report files)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_operator_accuracy.sh $<TARGET_FILE:operator_accuracy>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: checkpoint and resume are bit-identical" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_checkpoint.sh
         $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: compare.sh (interleaved builds, medians, identical series, bad input)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_compare.sh $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: bad-input catalogue (exit 2, message, no run folder)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_inputs.sh $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})

add_test(NAME "cli: run folders (refused commands leave them byte-identical, failures leave a summary)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_run_folder.sh $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: SIGTERM across a run's life, each resumed bit-identical"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_interrupts.sh $<TARGET_FILE:mpslab> ${PROJECT_SOURCE_DIR})
