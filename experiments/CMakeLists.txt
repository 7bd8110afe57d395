# experiments: scenario builders, configs, the runner and sweep engine, output writers, the mpslab command.
file(GLOB MPSLAB_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MPSLAB_EXPERIMENT_SOURCES EXCLUDE REGEX "/(main|cli)\\.cpp$")
add_library(mpslab_experiments STATIC ${MPSLAB_EXPERIMENT_SOURCES})
target_include_directories(mpslab_experiments PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${MPSLAB_GENERATED_DIR})
add_dependencies(mpslab_experiments mpslab_git_revision)
target_compile_definitions(mpslab_experiments PRIVATE
  MPSLAB_VERSION="${PROJECT_VERSION}"
  MPSLAB_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  MPSLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(mpslab_experiments PUBLIC mpslab_methods tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json fmt::fmt GSL::gsl)

# CLI11 stays in this one translation unit.
add_executable(mpslab ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(mpslab PRIVATE mpslab_experiments CLI11::CLI11)
set_target_properties(mpslab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Google Benchmark micro-benchmarks: one executable per file in experiments/benchmarks/.
if(MPSLAB_BENCHMARKS)
  file(GLOB MPSLAB_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
  foreach(source ${MPSLAB_BENCHMARK_SOURCES})
    get_filename_component(bench ${source} NAME_WE)
    add_executable(${bench} ${source})
    target_link_libraries(${bench} PRIVATE mpslab_experiments benchmark::benchmark_main)
    set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
  endforeach()
endif()

# The operator-accuracy study (experiments/operator_accuracy/README.md).
add_executable(operator_accuracy
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/operator_accuracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/settings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/test_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/arrangements.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/measure.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_accuracy/results.cpp)
target_link_libraries(operator_accuracy PRIVATE mpslab_operators GSL::gsl)
target_include_directories(operator_accuracy PRIVATE ${MPSLAB_GENERATED_DIR})
add_dependencies(operator_accuracy mpslab_git_revision)
target_compile_definitions(operator_accuracy PRIVATE MPSLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(operator_accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The linear-solver comparison (experiments/solver_comparison/README.md).
add_executable(solver_comparison ${CMAKE_CURRENT_SOURCE_DIR}/solver_comparison/solver_comparison.cpp)
target_link_libraries(solver_comparison PRIVATE mpslab_linear_solvers GSL::gsl)
set_target_properties(solver_comparison PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
