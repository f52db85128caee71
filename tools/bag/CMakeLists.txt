# dynobs_bag: ROS 1 bags (import and export) through Debian's ROS 1 libraries: rosbag_storage
# for the file, the message headers of sensor_msgs, nav_msgs, tf2_msgs, visualization_msgs and
# std_msgs, pcl_conversions for PointCloud2 <-> pcl::PCLPointCloud2. Files only: no ROS master,
# no roscpp node. Debian ships these without CMake packages, so the target is assembled here.
# rosbag/bag.h includes ROS 2's pluginlib (Debian builds it against it), whose headers sit one
# directory down and need ament_index_cpp's and rcpputils'.
find_path(DYNOBS_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
find_path(DYNOBS_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(DYNOBS_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader
          REQUIRED)
find_path(DYNOBS_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(DYNOBS_AMENT_INDEX_INCLUDE ament_index_cpp/get_package_prefix.hpp
          PATH_SUFFIXES ament_index_cpp REQUIRED)
find_path(DYNOBS_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils REQUIRED)
find_path(DYNOBS_PCL_CONVERSIONS_INCLUDE pcl_conversions/pcl_conversions.h REQUIRED)
set(DYNOBS_ROS_LIBRARIES)
foreach(lib rosbag_storage roslz4 rostime cpp_common roscpp_serialization console_bridge
            boost_filesystem)
  find_library(DYNOBS_LIB_${lib} ${lib} REQUIRED)
  list(APPEND DYNOBS_ROS_LIBRARIES ${DYNOBS_LIB_${lib}})
endforeach()

# The ROS 1 headers and libraries as one target (dynobs_bag and the tests that write bags).
add_library(dynobs_ros1 INTERFACE)
target_include_directories(
  dynobs_ros1 SYSTEM INTERFACE ${DYNOBS_ROSBAG_INCLUDE} ${DYNOBS_PLUGINLIB_INCLUDE}
  ${DYNOBS_CLASS_LOADER_INCLUDE} ${DYNOBS_AMENT_INDEX_INCLUDE} ${DYNOBS_RCPPUTILS_INCLUDE}
  ${DYNOBS_RCUTILS_INCLUDE} ${DYNOBS_PCL_CONVERSIONS_INCLUDE})
target_link_libraries(dynobs_ros1 INTERFACE ${DYNOBS_ROS_LIBRARIES} pcl_common)

file(GLOB DYNOBS_BAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_bag STATIC ${DYNOBS_BAG_SOURCES})
target_include_directories(dynobs_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_bag PUBLIC dynobs_io PRIVATE dynobs_ros1)
