cmake_minimum_required(VERSION 3.16)
project(mlps_bringup)

# No code: the launch files (launch/), the rostests of the running graph (test/), and the shipped
# configuration and artifacts. config/ and artifacts/ here are symlinks to the top-level folders,
# so that $(find mlps_bringup)/config/... resolves the same in the source tree (devel space) and in
# the install space, where both are installed side by side (their files refer to each other by
# relative paths, e.g. config/skills_server/../../artifacts/point/goal).
find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
foreach(dir config artifacts)
  # The real folder (a trailing / installs its contents, not the symlink).
  get_filename_component(real ${CMAKE_CURRENT_SOURCE_DIR}/${dir} REALPATH)
  install(DIRECTORY ${real}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The nodes the tests launch, built before the tests run (targets of this workspace when it is
  # one CMake project, as with catkin_make; an isolated build has built them already).
  set(MLPS_GRAPH_TARGETS "")
  foreach(t sim_node doorway_controller mlps_sim_nodelet skill_server collector trainer_node
            mlps_skills_nodelet mlps_make_artifact hps_node hps_trainer_node skill_client_example)
    if(TARGET ${t})
      list(APPEND MLPS_GRAPH_TARGETS ${t})
    endif()
  endforeach()
  file(GLOB ROSTESTS test/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t} DEPENDENCIES ${MLPS_GRAPH_TARGETS})
  endforeach()
  # ROS master loss mid-call (test/test_master_loss.py): a rostest cannot kill its own master,
  # so this test starts one of its own (rosmaster --core on a free port) and its nodes. One
  # string: run_tests.py would take the --option as its own.
  set(results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/master_loss.xml)
  catkin_run_tests_target(graph master_loss master_loss.xml
    COMMAND "${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_master_loss.py --gtest_output=xml:${results}"
    DEPENDENCIES ${MLPS_GRAPH_TARGETS})
endif()

# The install-space demo (test/install_demo.sh): installs this catkin_make workspace, then solves
# make demo's course from the install space with the source tree, devel and build hidden. Only
# where the whole workspace is one CMake project (catkin_make); scripts/check_build_tools.sh runs
# the same script on the install spaces of catkin_make_isolated, catkin build and colcon.
if(CATKIN_ENABLE_TESTING AND TARGET hps_node)
  get_filename_component(MLPS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  set(hide "")
  foreach(dir ${CMAKE_SOURCE_DIR} ${MLPS_ROOT}/config ${MLPS_ROOT}/artifacts ${MLPS_ROOT}/bench
              ${CATKIN_DEVEL_PREFIX} ${CMAKE_BINARY_DIR})
    list(APPEND hide --hide ${dir})
  endforeach()
  # One string: run_tests.py would take the --options as its own.
  string(JOIN " " cmd bash ${CMAKE_CURRENT_SOURCE_DIR}/test/install_demo.sh
         --install ${CMAKE_INSTALL_PREFIX} --cmake-build ${CMAKE_BINARY_DIR} ${hide}
         --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/install_demo.xml)
  catkin_run_tests_target(install demo install_demo.xml COMMAND "${cmd}"
    DEPENDENCIES ${MLPS_GRAPH_TARGETS})
endif()
