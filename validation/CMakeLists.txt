# The validation ladder: each rung is a folder with its scenes, its checker
# (reference + tolerance, next to each other) and a README citing the source.
add_library(softpair_validation STATIC
  rung.cpp
  fluid/fluid_rung.cpp
  capsule_shear/capsule_shear_rung.cpp
  membrane/membrane_rung.cpp
  shear_pair/shear_pair_rung.cpp
  duct_migration/duct_migration_rung.cpp
)
# Checkers read the digitised reference data shipped under data/reference.
target_compile_definitions(softpair_validation PRIVATE SOFTPAIR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(softpair_validation PUBLIC ${CMAKE_SOURCE_DIR}/validation)
target_link_libraries(softpair_validation PUBLIC softpair_lib)

# The hydrodynamic radius of a capsule from its settling speed (issue 15;
# capsule_shear/radius/README.md). A study tool, not a rung.
add_executable(capsule_settle capsule_shear/radius/settle.cpp)
target_link_libraries(capsule_settle PRIVATE softpair_lib)
