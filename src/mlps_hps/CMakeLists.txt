cmake_minimum_required(VERSION 3.16)
project(mlps_hps)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(catkin REQUIRED COMPONENTS roscpp mlps_sim mlps_skills mlps_msgs actionlib actionlib_msgs
  diagnostic_msgs
  visualization_msgs std_srvs)
find_package(Torch REQUIRED)  # Debian libtorch-dev 1.13, CPU only
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES mlps_hps_core
  CATKIN_DEPENDS roscpp mlps_sim mlps_skills mlps_msgs actionlib actionlib_msgs visualization_msgs
)

set(MLPS_WARNINGS -Wall -Wextra -Werror)
# Under AddressSanitizer (make test-sanitize) GCC 12 reports -Wmaybe-uninitialized inside
# libtorch's inlined headers (c10::optional<at::Generator> in Tensor::uniform_, networks.cpp): a
# false positive of the instrumentation, kept visible but not fatal there.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  list(APPEND MLPS_WARNINGS -Wno-error=maybe-uninitialized)
endif()
set(MLPS_BENCH_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../bench)

# The core libraries of mlps_skills and mlps_sim alone (catkin_LIBRARIES would bring their ROS
# libraries and roscpp): their targets in a catkin_make workspace, else their files.
set(MLPS_CORES "")
foreach(pkg mlps_sim mlps_skills)
  if(TARGET ${pkg}_core)
    list(APPEND MLPS_CORES ${pkg}_core)
  else()
    set(libs ${${pkg}_LIBRARIES})
    list(FILTER libs INCLUDE REGEX "${pkg}_core")
    list(APPEND MLPS_CORES ${libs})
    # Without the headers of its ROS dependencies (an isolated build lists them too).
    set(dirs ${${pkg}_INCLUDE_DIRS})
    list(FILTER dirs EXCLUDE REGEX "${MLPS_ROS_INCLUDE_REGEX}|/mlps_msgs/include$")
    include_directories(${dirs})
  endif()
endforeach()

# ROS-free core: everything in src/ except src/ros/ (nodes) and src/tools/ (one CLI per file);
# registries.cpp registers the agents and the doors family.
file(GLOB_RECURSE CORE_SOURCES src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/ros/.*")
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/tools/.*")
add_library(mlps_hps_core ${CORE_SOURCES})
target_include_directories(mlps_hps_core PUBLIC include)
# libtorch and Eigen headers warn under -Wextra: include them as system headers.
target_include_directories(mlps_hps_core SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(mlps_hps_core PUBLIC ${MLPS_CORES} ${TORCH_LIBRARIES} yaml-cpp)
target_compile_options(mlps_hps_core PRIVATE ${MLPS_WARNINGS})
mlps_check_ros_free(mlps_hps_core)

# One executable per source file, named after it, on the core library: the CLIs
# (src/tools/<name>.cpp: hps_train, hps_eval) and the benchmarks (top-level bench/bench_hps*.cpp;
# not tests).
function(mlps_hps_executables)
  foreach(src ${ARGN})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} mlps_hps_core)
    target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
  endforeach()
endfunction()
file(GLOB TOOL_SOURCES src/tools/*.cpp)
file(GLOB BENCH_SOURCES ${MLPS_BENCH_DIR}/bench_hps*.cpp)
# hps_render also needs mlps_sim's offscreen renderer (EGL, libpng), a target of this workspace
# only (not exported): built where that target exists.
list(FILTER TOOL_SOURCES EXCLUDE REGEX ".*/hps_render[.]cpp$")
mlps_hps_executables(${TOOL_SOURCES} ${BENCH_SOURCES})
if(TARGET mlps_sim_render)
  mlps_hps_executables(src/tools/hps_render.cpp)
  target_link_libraries(hps_render mlps_sim_render)
endif()

# ---- ROS layer (src/ros/): hps_node and its message conversions; the only code of this package
# that includes ros/ headers. Interfaces: README.md.
add_library(mlps_hps_ros src/ros/hps_conversions.cpp src/ros/hps_node.cpp src/ros/hps_trainer_node.cpp)
target_include_directories(mlps_hps_ros PUBLIC src/ros)
target_include_directories(mlps_hps_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(mlps_hps_ros PUBLIC mlps_hps_core ${catkin_LIBRARIES})
target_compile_options(mlps_hps_ros PRIVATE ${MLPS_WARNINGS})
add_dependencies(mlps_hps_ros ${catkin_EXPORTED_TARGETS})
if(TARGET mlps_sim_ros)
  add_dependencies(mlps_hps_ros mlps_sim_ros)
endif()
foreach(name hps_node hps_trainer_node)
  add_executable(${name} src/ros/${name}_main.cpp)
  target_link_libraries(${name} mlps_hps_ros)
  mlps_link_loopback_bind(${name})  # roscpp's servers on loopback (mlps_sim's CMake)
  target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
endforeach()

get_filename_component(MLPS_HPS_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures ABSOLUTE)
if(CATKIN_ENABLE_TESTING)
  # mlps_hps_core_test: test/test_*.cpp on the core; mlps_hps_ros_test: test/ros/test_*.cpp,
  # hps_node's conversions (no roscore needed). Both read the artifacts in test/fixtures/.
  foreach(suite core:test ros:test/ros)
    string(REPLACE ":" ";" suite ${suite})
    list(GET suite 0 lib)
    list(GET suite 1 dir)
    file(GLOB tests ${dir}/test_*.cpp)
    if(tests)
      catkin_add_gtest(mlps_hps_${lib}_test ${tests})
      target_link_libraries(mlps_hps_${lib}_test mlps_hps_${lib} gtest_main)
      target_compile_options(mlps_hps_${lib}_test PRIVATE ${MLPS_WARNINGS})
      target_compile_definitions(mlps_hps_${lib}_test PRIVATE MLPS_HPS_FIXTURES="${MLPS_HPS_FIXTURES}")
    endif()
  endforeach()
  # Fuzzing (test/fuzz/, `make fuzz`): the targets, their seeded random-input driver mlps_fuzz,
  # and mlps_hps_fuzz_test, which replays the kept inputs test/fuzz/regressions/.
  get_filename_component(MLPS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  add_library(mlps_fuzz_targets STATIC test/fuzz/fuzz_case.cpp test/fuzz/fuzz_targets.cpp)
  target_link_libraries(mlps_fuzz_targets PUBLIC mlps_hps_core)
  # fuzz_targets.cpp re-stamps weights.bin's checksum with mlps_skills' private binio::fnv1a64.
  target_include_directories(mlps_fuzz_targets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../mlps_skills/src)
  target_compile_options(mlps_fuzz_targets PRIVATE ${MLPS_WARNINGS})
  add_executable(mlps_fuzz test/fuzz/mlps_fuzz.cpp)
  catkin_add_gtest(mlps_hps_fuzz_test test/fuzz/test_fuzz_regressions.cpp)
  foreach(t mlps_fuzz mlps_hps_fuzz_test)
    target_link_libraries(${t} mlps_fuzz_targets)
    target_compile_options(${t} PRIVATE ${MLPS_WARNINGS})
    target_compile_definitions(${t} PRIVATE MLPS_ROOT="${MLPS_ROOT}")
  endforeach()
  target_link_libraries(mlps_hps_fuzz_test gtest_main)
endif()

# ---- Install space (catkin_make install, catkin build, colcon): the libraries, the CLIs
# (src/tools/: hps_train, hps_eval), the nodes and the public headers. The benchmarks stay in
# devel; the shipped HPS artifacts are installed by mlps_bringup.
set(MLPS_INSTALL_EXES hps_node hps_trainer_node)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  list(APPEND MLPS_INSTALL_EXES ${name})
endforeach()
install(TARGETS mlps_hps_core mlps_hps_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ${MLPS_INSTALL_EXES} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
