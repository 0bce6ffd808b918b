# Membrane mechanics (no fluid): mesh, in-plane elasticity (paper eqs. 1-2),
# dihedral bending (eq. 3), volume/inertia diagnostics and penalty, node
# repulsion, and the Capsule that combines them.
add_library(softpair_membrane STATIC
  mesh.cpp
  elasticity.cpp
  bending.cpp
  volume.cpp
  repulsion.cpp
  capsule.cpp
  mirror.cpp
)
target_include_directories(softpair_membrane PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_compile_options(softpair_membrane PRIVATE ${SOFTPAIR_FLAGS})
target_link_libraries(softpair_membrane PUBLIC Eigen3::Eigen)
