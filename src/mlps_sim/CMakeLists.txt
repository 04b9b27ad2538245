cmake_minimum_required(VERSION 3.16)
project(mlps_sim)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(catkin REQUIRED COMPONENTS roscpp mlps_msgs std_msgs geometry_msgs
  visualization_msgs rosgraph_msgs tf2_ros rosbag_storage)
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# cmake/mlps_ros_free.cmake (mlps_check_ros_free) goes to every package that finds mlps_sim.
catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES mlps_sim_core mlps_sim_ros mlps_loopback_bind
  CATKIN_DEPENDS roscpp mlps_msgs geometry_msgs visualization_msgs rosbag_storage
  CFG_EXTRAS mlps_ros_free.cmake mlps_loopback_bind.cmake
)
include(cmake/mlps_ros_free.cmake)
include(cmake/mlps_loopback_bind.cmake)

set(MLPS_WARNINGS -Wall -Wextra -Werror)

# models/*.xml embedded as strings (see include/mlps_sim/models.h).
file(GLOB MODEL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/models/*.xml)
set(EMBEDDED_MODELS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_models.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_MODELS_CPP}
  COMMAND ${CMAKE_COMMAND} -DMODELS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/models
          -DOUT=${EMBEDDED_MODELS_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_models.cmake
  DEPENDS ${MODEL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_models.cmake
  COMMENT "Embedding MJCF models")

# ROS-free core: everything in src/ except src/ros/ (checked by mlps_check_ros_free). src/common/
# holds the utilities every package's tools share (command line, compute threads).
file(GLOB_RECURSE CORE_SOURCES src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/ros/.*")
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/render/.*")
add_library(mlps_sim_core ${CORE_SOURCES} ${EMBEDDED_MODELS_CPP})
target_include_directories(mlps_sim_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(mlps_sim_core PUBLIC mujoco::mujoco yaml-cpp ${CMAKE_DL_LIBS})
target_compile_options(mlps_sim_core PRIVATE ${MLPS_WARNINGS})
mlps_check_ros_free(mlps_sim_core)

# mlps_sim_render (src/render/, include/mlps_sim/render/): offscreen pictures of a simulation on
# a headless EGL context, PNG files (libpng). A library of its own so that only what renders
# (hps_render, its test) needs libEGL; not exported to catkin_LIBRARIES for the same reason.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PNG REQUIRED)
file(GLOB RENDER_SOURCES src/render/*.cpp)
add_library(mlps_sim_render ${RENDER_SOURCES})
target_include_directories(mlps_sim_render PUBLIC include)
target_link_libraries(mlps_sim_render PUBLIC mlps_sim_core OpenGL::EGL PNG::PNG)
target_compile_options(mlps_sim_render PRIVATE ${MLPS_WARNINGS})
mlps_check_ros_free(mlps_sim_render)

# episode_digest: one digest of seeded episodes per robot x family, to compare two builds.
add_executable(episode_digest tools/episode_digest.cpp)
target_link_libraries(episode_digest mlps_sim_core)
target_compile_options(episode_digest PRIVATE ${MLPS_WARNINGS})

if(CATKIN_ENABLE_TESTING)
  file(GLOB CORE_TESTS test/test_*.cpp)
  catkin_add_gtest(mlps_sim_core_test ${CORE_TESTS})
  target_link_libraries(mlps_sim_core_test mlps_sim_core gtest_main)
  target_compile_options(mlps_sim_core_test PRIVATE ${MLPS_WARNINGS})
  # test_config_files.cpp loads every robot/family YAML under config/.
  get_filename_component(MLPS_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../config ABSOLUTE)
  target_compile_definitions(mlps_sim_core_test PRIVATE MLPS_CONFIG_DIR="${MLPS_CONFIG_DIR}")
  # The renderer's tests: skipped (GTEST_SKIP, with the reason) where no EGL context can be made.
  file(GLOB RENDER_TESTS test/render/test_*.cpp)
  catkin_add_gtest(mlps_sim_render_test ${RENDER_TESTS})
  target_link_libraries(mlps_sim_render_test mlps_sim_render gtest_main)
  target_compile_options(mlps_sim_render_test PRIVATE ${MLPS_WARNINGS})
  target_compile_definitions(mlps_sim_render_test PRIVATE MLPS_CONFIG_DIR="${MLPS_CONFIG_DIR}")
endif()

# Simulator benchmark (bench/bench_sim.cpp, run by bench/run_all.sh; not a test): catkin puts it
# in devel/lib/mlps_sim/bench_sim.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../../bench/bench_sim.cpp)
  add_executable(bench_sim ${CMAKE_CURRENT_SOURCE_DIR}/../../bench/bench_sim.cpp)
  target_link_libraries(bench_sim mlps_sim_core)
  target_compile_options(bench_sim PRIVATE ${MLPS_WARNINGS})
endif()

# ---- ROS layer (src/ros/): sim_node, the demo controller and the message conversions; the only
# code here that includes ros/ headers. See README.md for the nodes' interfaces.
get_filename_component(MLPS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_library(mlps_sim_ros src/ros/conversions.cpp src/ros/xmlrpc_yaml.cpp src/ros/node_params.cpp
  src/ros/sim_node.cpp src/ros/inprocess_sim.cpp src/ros/graceful_shutdown.cpp
  src/ros/scene_markers.cpp
  src/ros/bag_reader.cpp)  # bag_reader: the trainer nodes' bag input (mlps_skills, mlps_hps)
target_include_directories(mlps_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(mlps_sim_ros PUBLIC mlps_sim_core ${catkin_LIBRARIES})
target_compile_options(mlps_sim_ros PRIVATE ${MLPS_WARNINGS})
add_dependencies(mlps_sim_ros ${catkin_EXPORTED_TARGETS})
# The bind() interposer every node executable links (cmake/mlps_loopback_bind.cmake) and
# skills_inprocess.launch / record.launch preload into Debian's nodelet and rosbag: libc only, no ROS.
add_library(mlps_loopback_bind SHARED src/ros/loopback_bind.cpp)
target_link_libraries(mlps_loopback_bind ${CMAKE_DL_LIBS})
target_compile_options(mlps_loopback_bind PRIVATE ${MLPS_WARNINGS})
foreach(exe sim_node:sim_node_main doorway_controller:doorway_controller_node)
  string(REPLACE ":" ";" exe ${exe})
  list(GET exe 0 name)
  list(GET exe 1 src)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/${src}.cpp)
    add_executable(${name} src/ros/${src}.cpp)
    target_link_libraries(${name} mlps_sim_ros)
    mlps_link_loopback_bind(${name})
    target_compile_options(${name} PRIVATE ${MLPS_WARNINGS})
  endif()
endforeach()

# sim_node as a nodelet (nodelet_plugins.xml, mlps_sim/SimNodelet): a library of its own, opened
# by the nodelet manager; the executables do not link it.
find_package(nodelet REQUIRED)
add_library(mlps_sim_nodelet src/ros/sim_nodelet.cpp)
target_include_directories(mlps_sim_nodelet PRIVATE ${nodelet_INCLUDE_DIRS})
target_link_libraries(mlps_sim_nodelet mlps_sim_ros ${nodelet_LIBRARIES})
target_compile_options(mlps_sim_nodelet PRIVATE ${MLPS_WARNINGS})

# ros.lockstep_steps_per_s (bench/ros_lockstep.sh runs it against a live sim_node; named so that
# bench/run_all.sh does not start it on its own).
add_executable(bench_ros_lockstep ${MLPS_ROOT}/bench/bench_ros_lockstep.cpp)
set_target_properties(bench_ros_lockstep PROPERTIES OUTPUT_NAME ros_lockstep_client)
target_link_libraries(bench_ros_lockstep mlps_sim_ros)
mlps_link_loopback_bind(bench_ros_lockstep)
target_compile_options(bench_ros_lockstep PRIVATE ${MLPS_WARNINGS})

if(CATKIN_ENABLE_TESTING)
  # Conversions and rosparam -> YAML, no roscore needed.
  file(GLOB ROS_UNIT_TESTS test/ros/test_*.cpp)
  if(ROS_UNIT_TESTS)
    catkin_add_gtest(mlps_sim_ros_test ${ROS_UNIT_TESTS})
    target_link_libraries(mlps_sim_ros_test mlps_sim_ros gtest_main)
    target_compile_options(mlps_sim_ros_test PRIVATE ${MLPS_WARNINGS})
    target_compile_definitions(mlps_sim_ros_test PRIVATE MLPS_ROOT="${MLPS_ROOT}")
  endif()
  # The bind() interposer, through plain sockets and through libxmlrpcpp (no roscore needed).
  catkin_add_gtest(mlps_loopback_bind_test test/loopback/test_loopback_bind.cpp)
  target_include_directories(mlps_loopback_bind_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(mlps_loopback_bind_test ${catkin_LIBRARIES} gtest_main)
  mlps_link_loopback_bind(mlps_loopback_bind_test)
  target_compile_options(mlps_loopback_bind_test PRIVATE ${MLPS_WARNINGS})
  # The integration tests of the running graph (top-level test/) are registered by mlps_hps, the
  # package that depends on all the others.
endif()

# ---- Install space (catkin_make install, catkin build, colcon): the libraries, nodes and tools,
# the public headers, the nodelet plugin description and the MJCF models (the binaries carry the
# models embedded; the files are installed for reading). The benchmarks stay in devel.
install(TARGETS mlps_sim_core mlps_sim_ros mlps_sim_nodelet mlps_loopback_bind
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
foreach(exe sim_node doorway_controller episode_digest)
  if(TARGET ${exe})
    install(TARGETS ${exe} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
endforeach()
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
