# The native benchmarks (`npm run bench` configures build/bench with
# -DQUATKIT_BENCHMARKS=ON): quatkit's batch kernels against Eigen and GLM,
# timed by Google Benchmark.  Off by default: nothing here is built by a
# consumer or by the test builds except through bench/run.mjs and
# tests/bench/, which configure their own tree.
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)

add_executable(quatkit_batch_bench native/batch_bench.cpp)
target_link_libraries(quatkit_batch_bench PRIVATE quatkit::quatkit benchmark::benchmark Eigen3::Eigen glm::glm)
target_compile_features(quatkit_batch_bench PRIVATE cxx_std_17)
# What a user who wants speed compiles with.  FMA contraction is left at the
# compiler's default for every library alike (quatkit's bit-for-bit
# agreement with wasm is claimed for the test builds, not this one).
target_compile_options(quatkit_batch_bench PRIVATE -O3 -march=native -Wall -Wextra)

# Rigid motion (issue 13): transforming points and skinning, against Eigen and GLM.
add_executable(quatkit_rigid_bench native/rigid_bench.cpp)
target_link_libraries(quatkit_rigid_bench PRIVATE quatkit::quatkit benchmark::benchmark Eigen3::Eigen glm::glm)
target_compile_features(quatkit_rigid_bench PRIVATE cxx_std_17)
target_compile_options(quatkit_rigid_bench PRIVATE -O3 -march=native -Wall -Wextra)

# Sampling a keyframe track (quatkit/keyframe_track.hpp) against a hand loop of
# Eigen's slerp, and the C² spline: `build/bench/bench/quatkit_track_bench`.
add_executable(quatkit_track_bench native/track_bench.cpp)
target_link_libraries(quatkit_track_bench PRIVATE quatkit::quatkit benchmark::benchmark Eigen3::Eigen)
target_compile_features(quatkit_track_bench PRIVATE cxx_std_17)
target_compile_options(quatkit_track_bench PRIVATE -O3 -march=native -Wall -Wextra)
