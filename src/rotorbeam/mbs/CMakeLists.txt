add_library(rotorbeam_mbs model.cc root_chain.cc chain_jacobian.cc force_law.cc force_element.cc radial_axis.cc time_functions.cc structural_damping.cc)
target_include_directories(rotorbeam_mbs PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_mbs PUBLIC rotorbeam_ffr PRIVATE ${ROTORBEAM_FMT})
rotorbeam_warnings(rotorbeam_mbs)

rotorbeam_test(mbs_test SOURCES test/force_element_test.cc LIBS rotorbeam_mbs)
