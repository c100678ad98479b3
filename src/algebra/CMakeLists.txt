# Vector3, Quaternion, DualQuaternion over the number type.
add_library(quatcalc_algebra STATIC algebra.cpp rotation.cpp op_counts.cpp)
target_include_directories(quatcalc_algebra PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatcalc_algebra PUBLIC quatcalc_number Eigen3::Eigen)
