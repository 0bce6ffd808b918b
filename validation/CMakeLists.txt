# The validation ladder: each rung is a folder with its scenes, its checker
# (reference + tolerance, next to each other) and a README citing the source.
add_library(softpair_validation STATIC
  rung.cpp
  fluid/fluid_rung.cpp
)
target_include_directories(softpair_validation PUBLIC ${CMAKE_SOURCE_DIR}/validation)
target_link_libraries(softpair_validation PUBLIC softpair_lib)
