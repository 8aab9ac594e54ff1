add_library(rotorbeam_math symmetric_eigen.cc lapack.cc)
target_include_directories(rotorbeam_math PUBLIC ${PROJECT_SOURCE_DIR}/src)
# dlopen for LAPACK (math/lapack.h): in glibc's libc since 2.34, libdl on older systems.
target_link_libraries(rotorbeam_math PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})
rotorbeam_warnings(rotorbeam_math)

rotorbeam_test(math_test SOURCES test/rotation_test.cc test/hermite_test.cc test/jet2_test.cc
                   test/real_sparse_product_test.cc test/symmetric_eigen_test.cc test/lapack_test.cc
                   LIBS rotorbeam_math)
