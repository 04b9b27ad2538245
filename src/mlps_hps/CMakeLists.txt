cmake_minimum_required(VERSION 3.16)
project(mlps_hps)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(catkin REQUIRED COMPONENTS roscpp mlps_sim mlps_skills mlps_msgs actionlib actionlib_msgs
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
set(MLPS_BENCH_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../bench)

# ROS-free core: everything in src/ except src/ros/ (nodes) and src/tools/ (one CLI per file).
file(GLOB_RECURSE CORE_SOURCES src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/ros/.*")
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/tools/.*")
add_library(mlps_hps_core ${CORE_SOURCES})
target_include_directories(mlps_hps_core PUBLIC include)
# libtorch and Eigen headers warn under -Wextra: include them as system headers.
target_include_directories(mlps_hps_core SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${TORCH_INCLUDE_DIRS}
  ${EIGEN3_INCLUDE_DIR})
target_link_libraries(mlps_hps_core PUBLIC ${catkin_LIBRARIES} ${TORCH_LIBRARIES} yaml-cpp)
target_compile_options(mlps_hps_core PRIVATE ${MLPS_WARNINGS})
foreach(dep mlps_sim_core mlps_skills_core)  # same-workspace build: build those first
  if(TARGET ${dep})
    add_dependencies(mlps_hps_core ${dep})
  endif()
endforeach()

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
mlps_hps_executables(${TOOL_SOURCES} ${BENCH_SOURCES})

# ---- ROS layer (src/ros/): hps_node and its message conversions; the only code of this package
# that includes ros/ headers. Interfaces: README.md.
add_library(mlps_hps_ros src/ros/hps_conversions.cpp src/ros/hps_node.cpp src/ros/hps_trainer_node.cpp)
target_include_directories(mlps_hps_ros PUBLIC src/ros)
target_link_libraries(mlps_hps_ros PUBLIC mlps_hps_core ${catkin_LIBRARIES})
target_compile_options(mlps_hps_ros PRIVATE ${MLPS_WARNINGS})
add_dependencies(mlps_hps_ros ${catkin_EXPORTED_TARGETS})
if(TARGET mlps_sim_ros)
  add_dependencies(mlps_hps_ros mlps_sim_ros)
endif()
foreach(name hps_node hps_trainer_node)
  add_executable(${name} src/ros/${name}_main.cpp)
  target_link_libraries(${name} mlps_hps_ros)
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
endif()
