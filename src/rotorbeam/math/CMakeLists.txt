add_library(rotorbeam_math INTERFACE)
target_include_directories(rotorbeam_math INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorbeam_math INTERFACE Eigen3::Eigen)

rotorbeam_test(math_test SOURCES test/rotation_test.cc test/hermite_test.cc test/jet2_test.cc
                   test/real_sparse_product_test.cc LIBS rotorbeam_math)
