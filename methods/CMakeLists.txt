# methods: simulation state and time steps (MPS step, DEM, rigid groups, coupling).
file(GLOB MPSLAB_METHOD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpslab_methods STATIC ${MPSLAB_METHOD_SOURCES})
target_include_directories(mpslab_methods PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpslab_methods PUBLIC mpslab_operators mpslab_linear_solvers OpenMP::OpenMP_CXX fmt::fmt)
