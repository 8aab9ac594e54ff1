add_library(rotorbeam_mbs model.cc root_chain.cc chain_jacobian.cc radial_axis.cc time_functions.cc structural_damping.cc)
target_include_directories(rotorbeam_mbs PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_mbs PUBLIC rotorbeam_ffr PRIVATE fmt::fmt)
rotorbeam_warnings(rotorbeam_mbs)
