# Package boundaries of the mlps_* packages, checked when CMake configures (catkin exports this
# file to the packages that depend on mlps_sim, as a CFG_EXTRAS of mlps_sim).
#
# mlps_check_ros_free(<target>...): fails the configure step if a core library reaches ROS,
# through
#   - its link closure: LINK_LIBRARIES and, recursively, the INTERFACE_LINK_LIBRARIES of every
#     target in it, matched against the ROS client libraries and our own *_ros / *_nodelet
#     targets;
#   - its include path: INCLUDE_DIRECTORIES and the INTERFACE_INCLUDE_DIRECTORIES of the linked
#     targets, matched against ROS-only include directories (the generated message headers of
#     the devel space, xmlrpcpp). The ROS headers themselves live in /usr/include on Debian, so
#     the include path alone cannot keep them out:
#   - its sources and the package's public headers (but include/<pkg>/ros/): no #include of
#     ros/, xmlrpcpp/, actionlib/, rosbag/, nodelet/ or mlps_msgs/.
# It also links the target with --no-undefined, so that a ROS call that slipped through as a
# header-only include fails at link time instead of resolving later in a node's process.
set(MLPS_ROS_LIBRARY_REGEX
    "(^|/|-l)(lib)?(roscpp|roscpp_serialization|rosconsole[a-z_0-9]*|rostime|xmlrpcpp|cpp_common|rosbag[a-z_]*|actionlib|nodelet[a-z_]*|bondcpp|class_loader|message_filters|tf2_ros|roslib|topic_tools)([.]so.*|[.]a)?$|^mlps_[a-z]+_(ros|nodelet)$")
set(MLPS_ROS_INCLUDE_REGEX "/xmlrpcpp$|/devel[^/]*/include$")
set(MLPS_ROS_SOURCE_REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](ros|xmlrpcpp|actionlib|rosbag|nodelet|mlps_msgs)/")

# Appends to <out> the link items of <target> and of the targets it links, once each.
function(_mlps_link_closure target out)
  set(seen ${${out}})
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue item)
    # $<LINK_ONLY:x> and other single-argument generator expressions: look at x.
    string(REGEX REPLACE "^\\$<[A-Z_]+:(.*)>$" "\\1" item "${item}")
    if(item STREQUAL "" OR item IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${item})
    if(TARGET ${item})
      get_target_property(type ${item} TYPE)
      set(links "")
      if(NOT type STREQUAL "INTERFACE_LIBRARY" AND item STREQUAL target)
        get_target_property(links ${item} LINK_LIBRARIES)
      endif()
      get_target_property(interface ${item} INTERFACE_LINK_LIBRARIES)
      foreach(l ${links} ${interface})
        if(l AND NOT l MATCHES "-NOTFOUND$")
          list(APPEND queue ${l})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(mlps_check_ros_free)
  foreach(target ${ARGN})
    set(closure "")
    _mlps_link_closure(${target} closure)
    get_target_property(dirs ${target} INCLUDE_DIRECTORIES)
    if(NOT dirs)
      set(dirs "")
    endif()
    set(problems "")
    foreach(item ${closure})
      if(item MATCHES "${MLPS_ROS_LIBRARY_REGEX}")
        list(APPEND problems "links ${item}")
      endif()
      if(TARGET ${item})
        get_target_property(interface_dirs ${item} INTERFACE_INCLUDE_DIRECTORIES)
        if(interface_dirs)
          list(APPEND dirs ${interface_dirs})
        endif()
      endif()
    endforeach()
    foreach(dir ${dirs})
      if(dir MATCHES "${MLPS_ROS_INCLUDE_REGEX}")
        list(APPEND problems "includes ${dir}")
      endif()
    endforeach()
    get_target_property(sources ${target} SOURCES)
    get_target_property(source_dir ${target} SOURCE_DIR)
    # The package's public headers too, except those of its ROS layer (include/<pkg>/ros/).
    file(GLOB_RECURSE headers ${source_dir}/include/*.h)
    list(FILTER headers EXCLUDE REGEX "/include/[^/]+/ros/")
    list(APPEND sources ${headers})
    foreach(src ${sources})
      if(NOT IS_ABSOLUTE ${src})
        set(src ${source_dir}/${src})
      endif()
      if(EXISTS ${src} AND NOT IS_DIRECTORY ${src})
        file(STRINGS ${src} lines REGEX "${MLPS_ROS_SOURCE_REGEX}")
        foreach(line ${lines})
          list(APPEND problems "${src}: ${line}")
        endforeach()
      endif()
    endforeach()
    if(problems)
      list(REMOVE_DUPLICATES problems)
      string(REPLACE ";" "\n  " problems "${problems}")
      message(FATAL_ERROR "${target} is a ROS-free core library (nodes and ROS code go in the "
                          "package's *_ros library, under src/ros/), but it\n  ${problems}")
    endif()
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endforeach()
endfunction()
