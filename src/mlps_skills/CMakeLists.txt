cmake_minimum_required(VERSION 3.16)
project(mlps_skills)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(catkin REQUIRED COMPONENTS roscpp mlps_sim mlps_msgs)
find_package(Torch REQUIRED)  # Debian libtorch-dev 1.13, CPU only
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# Downstream packages (mlps_hps) get libtorch's API headers too; /usr/include itself is left out
# because a -I/usr/include breaks the compiler's #include_next chain.
set(MLPS_EXPORT_INCLUDES include ${EIGEN3_INCLUDE_DIR})
foreach(dir ${TORCH_INCLUDE_DIRS})
  if(NOT dir STREQUAL "/usr/include")
    list(APPEND MLPS_EXPORT_INCLUDES ${dir})
  endif()
endforeach()
# The Python client (src/mlps_skills/client.py, setup.py): import mlps_skills.client.
catkin_python_setup()

catkin_package(
  INCLUDE_DIRS ${MLPS_EXPORT_INCLUDES}
  LIBRARIES mlps_skills_core
  CATKIN_DEPENDS roscpp mlps_sim mlps_msgs
)

set(MLPS_WARNINGS -Wall -Wextra -Werror)
# Under AddressSanitizer (make test-sanitize) GCC 12 reports -Wmaybe-uninitialized inside
# libtorch's inlined headers (c10::optional<at::Generator> in Tensor::uniform_, networks.cpp): a
# false positive of the instrumentation, kept visible but not fatal there.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  list(APPEND MLPS_WARNINGS -Wno-error=maybe-uninitialized)
endif()
set(MLPS_BENCH_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../bench)

# mlps_sim's core library alone (catkin_LIBRARIES would bring mlps_sim_ros and roscpp): its
# target in a catkin_make workspace, else its file from mlps_sim_LIBRARIES.
if(TARGET mlps_sim_core)
  set(MLPS_SIM_CORE mlps_sim_core)
else()
  set(MLPS_SIM_CORE ${mlps_sim_LIBRARIES})
  list(FILTER MLPS_SIM_CORE INCLUDE REGEX "mlps_sim_core")
  # mlps_sim's own headers, without those of its ROS dependencies (mlps_sim_INCLUDE_DIRS has both
  # in an isolated build: catkin_make_isolated, catkin build, colcon).
  set(MLPS_SIM_INCLUDES ${mlps_sim_INCLUDE_DIRS})
  list(FILTER MLPS_SIM_INCLUDES EXCLUDE REGEX "${MLPS_ROS_INCLUDE_REGEX}|/mlps_msgs/include$")
  include_directories(${MLPS_SIM_INCLUDES})
endif()

# ROS-free core: everything in src/ except src/ros/ (nodes) and src/tools/ (one CLI per file), in
# rooms: learning/ (networks, SAC, encoders, losses, trainer, replay), artifacts/ (weights and
# artifact files), runtime/ (skills, skill runner, scripted controllers), analysis/ (DTW CV,
# z-sweep); registries.cpp registers the skill kinds and scripted controllers.
file(GLOB_RECURSE CORE_SOURCES src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/ros/.*")
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/tools/.*")
add_library(mlps_skills_core ${CORE_SOURCES})
# src/: the private headers of the rooms (artifacts/binary_io.h, artifacts/artifact_yaml.h).
target_include_directories(mlps_skills_core PUBLIC include PRIVATE src)
# libtorch and Eigen headers warn under -Wextra: include them as system headers.
target_include_directories(mlps_skills_core SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(mlps_skills_core PUBLIC ${MLPS_SIM_CORE} ${TORCH_LIBRARIES} yaml-cpp ${CMAKE_DL_LIBS})
target_compile_options(mlps_skills_core PRIVATE ${MLPS_WARNINGS})
mlps_check_ros_free(mlps_skills_core)

# One CLI per src/tools/<name>.cpp, named <name> (mlps_train, mlps_eval, ...).
file(GLOB TOOL_SOURCES src/tools/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} mlps_skills_core)
  target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
endforeach()

# Benchmarks (top-level bench/bench_mlps_<x>.cpp -> target bench_mlps_<x>); not tests.
file(GLOB BENCH_SOURCES ${MLPS_BENCH_DIR}/bench_mlps_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} mlps_skills_core)
  target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
endforeach()

if(CATKIN_ENABLE_TESTING)
  file(GLOB CORE_TESTS test/test_*.cpp)
  if(CORE_TESTS)
    catkin_add_gtest(mlps_skills_core_test ${CORE_TESTS})
    target_link_libraries(mlps_skills_core_test mlps_skills_core gtest_main)
    target_compile_options(mlps_skills_core_test PRIVATE ${MLPS_WARNINGS})
    # test_tool_arguments.cpp runs the CLI itself.
    add_dependencies(mlps_skills_core_test mlps_eval)
    target_compile_definitions(mlps_skills_core_test PRIVATE MLPS_EVAL_BIN="$<TARGET_FILE:mlps_eval>")
  endif()
  # The MLPS acceptance learning test (fast profile of config/skills/point_goal.yaml, ~3.5 min of
  # one core): its thresholds and the measured values are in the source.
  catkin_add_gtest(mlps_skills_learning_test test/learning/test_mlps_learning.cpp)
  if(TARGET mlps_skills_learning_test)
    target_link_libraries(mlps_skills_learning_test mlps_skills_core gtest_main)
    target_compile_options(mlps_skills_learning_test PRIVATE ${MLPS_WARNINGS})
  endif()
endif()

# ---- ROS layer (src/ros/): skill_server, collector and trainer nodes; the only code of this
# package that includes ros/ headers. Interfaces: README.md.
find_package(actionlib REQUIRED)
find_package(std_srvs REQUIRED)
find_package(rosbag REQUIRED)
find_package(diagnostic_msgs REQUIRED)  # skill_server's /diagnostics (src/ros/skill_diagnostics.h)
get_filename_component(MLPS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
file(GLOB ROS_LIB_SOURCES src/ros/*.cpp)
list(FILTER ROS_LIB_SOURCES EXCLUDE REGEX ".*_(main|nodelet)\\.cpp$")
add_library(mlps_skills_ros ${ROS_LIB_SOURCES})
target_include_directories(mlps_skills_ros PUBLIC src/ros ${catkin_INCLUDE_DIRS} ${actionlib_INCLUDE_DIRS}
  ${std_srvs_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS})
target_link_libraries(mlps_skills_ros PUBLIC mlps_skills_core ${catkin_LIBRARIES} ${actionlib_LIBRARIES}
  ${rosbag_LIBRARIES})
target_compile_options(mlps_skills_ros PRIVATE ${MLPS_WARNINGS})
add_dependencies(mlps_skills_ros ${catkin_EXPORTED_TARGETS})
# One node per src/ros/<name>_main.cpp, named <name> (skill_server, collector, trainer_node).
file(GLOB ROS_MAINS src/ros/*_main.cpp)
foreach(src ${ROS_MAINS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_main$" "" name ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} mlps_skills_ros)
  mlps_link_loopback_bind(${name})  # roscpp's servers on loopback (mlps_sim's CMake)
  target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
endforeach()
# skill_server as a nodelet (nodelet_plugins.xml, mlps_skills/SkillServerNodelet): a library of
# its own, opened by the nodelet manager; the executables do not link it.
find_package(nodelet REQUIRED)
add_library(mlps_skills_nodelet src/ros/skill_server_nodelet.cpp)
target_include_directories(mlps_skills_nodelet PRIVATE ${nodelet_INCLUDE_DIRS})
target_link_libraries(mlps_skills_nodelet mlps_skills_ros ${nodelet_LIBRARIES})
target_compile_options(mlps_skills_nodelet PRIVATE ${MLPS_WARNINGS})
# Examples (examples/*.cpp -> <name>_example) and the rostest/benchmark helpers.
file(GLOB EXAMPLE_SOURCES examples/*.cpp)
foreach(src ${EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name}_example ${src})
  target_link_libraries(${name}_example mlps_skills_ros)
  mlps_link_loopback_bind(${name}_example)
  target_compile_options(${name}_example PRIVATE ${MLPS_WARNINGS})
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/tools/mlps_make_artifact.cpp)
  add_executable(mlps_make_artifact test/tools/mlps_make_artifact.cpp)
  target_link_libraries(mlps_make_artifact mlps_skills_core)
  target_compile_options(mlps_make_artifact PRIVATE ${MLPS_WARNINGS})
endif()
# skills.ros_call_overhead_ratio / skills.calls_per_s against a running graph (bench/skills_ros.sh).
if(EXISTS ${MLPS_ROOT}/bench/skills_ros_client.cpp)
  add_executable(skills_ros_client ${MLPS_ROOT}/bench/skills_ros_client.cpp)
  target_link_libraries(skills_ros_client mlps_skills_ros)
  mlps_link_loopback_bind(skills_ros_client)
  target_compile_options(skills_ros_client PRIVATE ${MLPS_WARNINGS})
endif()
if(CATKIN_ENABLE_TESTING)
  file(GLOB ROS_UNIT_TESTS test/ros/test_*.cpp)
  if(ROS_UNIT_TESTS)
    catkin_add_gtest(mlps_skills_ros_test ${ROS_UNIT_TESTS})
    target_link_libraries(mlps_skills_ros_test mlps_skills_ros gtest_main)
    target_compile_options(mlps_skills_ros_test PRIVATE ${MLPS_WARNINGS})
  endif()
endif()

# ---- Install space (catkin_make install, catkin build, colcon): the libraries, the CLIs
# (src/tools/), the nodes (src/ros/*_main.cpp), the examples, the public headers, the nodelet
# plugin description and the Python example client (the mlps_skills Python package itself is
# installed by catkin_python_setup). The benchmarks and the rostest helpers stay in devel.
install(TARGETS mlps_skills_core mlps_skills_ros mlps_skills_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
set(MLPS_INSTALL_EXES "")
foreach(src ${TOOL_SOURCES} ${ROS_MAINS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_main$" "" name ${name})
  list(APPEND MLPS_INSTALL_EXES ${name})
endforeach()
foreach(src ${EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  list(APPEND MLPS_INSTALL_EXES ${name}_example)
endforeach()
install(TARGETS ${MLPS_INSTALL_EXES} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS examples/skill_client.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
