add_library(rotorbeam_ffr element_terms.cc load_terms.cc point_load_jacobian.cc)
target_include_directories(rotorbeam_ffr PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_ffr PUBLIC rotorbeam_beam)
rotorbeam_warnings(rotorbeam_ffr)

rotorbeam_test(ffr_test SOURCES test/ffr_test.cc LIBS rotorbeam_ffr)
rotorbeam_test(point_load_jacobian_test SOURCES test/point_load_jacobian_test.cc
               LIBS rotorbeam_ffr)
