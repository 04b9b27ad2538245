cmake_minimum_required(VERSION 3.16)
project(mlps_sim)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(catkin REQUIRED COMPONENTS roscpp mlps_msgs std_msgs geometry_msgs
  visualization_msgs rosgraph_msgs tf2_ros)
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES mlps_sim_core
  CATKIN_DEPENDS roscpp mlps_msgs
)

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

# ROS-free core: no ros/ include anywhere below src/ except *_node* and ros_* files.
file(GLOB_RECURSE CORE_SOURCES src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/ros/.*")
add_library(mlps_sim_core ${CORE_SOURCES} ${EMBEDDED_MODELS_CPP})
target_include_directories(mlps_sim_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(mlps_sim_core PUBLIC mujoco::mujoco yaml-cpp)
target_compile_options(mlps_sim_core PRIVATE ${MLPS_WARNINGS})

if(CATKIN_ENABLE_TESTING)
  file(GLOB CORE_TESTS test/test_*.cpp)
  catkin_add_gtest(mlps_sim_core_test ${CORE_TESTS})
  target_link_libraries(mlps_sim_core_test mlps_sim_core gtest_main)
  target_compile_options(mlps_sim_core_test PRIVATE ${MLPS_WARNINGS})
endif()
