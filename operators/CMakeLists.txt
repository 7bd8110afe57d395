# operators: what acts on a particle cloud. Knows nothing of methods/ or experiments/.
file(GLOB MPSLAB_OPERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MPSLAB_OPERATOR_SOURCES EXCLUDE REGEX "alpha_shape.*\\.cpp$")

# CGAL lives in its own small library, linked PRIVATE: its -frounding-math must not reach the hot loops.
add_library(mpslab_alpha_shape STATIC ${CMAKE_CURRENT_SOURCE_DIR}/alpha_shape.cpp)
target_include_directories(mpslab_alpha_shape PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpslab_alpha_shape PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)

add_library(mpslab_operators STATIC ${MPSLAB_OPERATOR_SOURCES})
target_include_directories(mpslab_operators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpslab_operators PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX mpslab_alpha_shape)
