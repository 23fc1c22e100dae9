cmake_minimum_required(VERSION 3.18)
project(sloshing_vessel_sim LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SVS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SVS_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(SVS_WERROR "Treat warnings in project code as errors" OFF)

# Warnings for project code only (set per target, never globally).
set(SVS_WARNINGS -Wall -Wextra -Wpedantic)
if(SVS_WERROR)
  list(APPEND SVS_WARNINGS -Werror)
endif()
if(SVS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs sensor_msgs rosgraph_msgs std_srvs tf2 tf2_ros tf2_geometry_msgs
  diagnostic_updater visualization_msgs message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_path(CERF_INCLUDE_DIR cerf.h REQUIRED)
find_library(CERF_LIBRARY cerf REQUIRED)

add_message_files(FILES WaveProfile.msg SeaState.msg TankFreeSurface.msg LoadBreakdown.msg)
add_service_files(FILES SetSeaState.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES svs_core
  CATKIN_DEPENDS roscpp std_msgs geometry_msgs sensor_msgs rosgraph_msgs std_srvs tf2 tf2_ros
  diagnostic_updater visualization_msgs message_runtime)

# ---------------------------------------------------------------------------------------------
# Core: ROS-free solver library (Eigen, std, libcerf). Its tests link only this target.
add_library(svs_core
  src/core/bem/boundary_mesh.cpp
  src/core/bem/cerf_bridge.c
  src/core/bem/laplace_bem.cpp
  src/core/bem/quadrature.cpp
  src/core/bem/transient_green_function.cpp
  src/core/body/planar_motion.cpp
  src/core/body/rigid_body.cpp
  src/core/common/config_error.cpp
  src/core/common/step_recovery.cpp
  src/core/coupling/coupled_simulation.cpp
  src/core/diagnostics/record_statistics.cpp
  src/core/geometry/bspline_curve.cpp
  src/core/hull/hull_section.cpp
  src/core/hull/hydrostatics.cpp
  src/core/hull/wetted_surface.cpp
  src/core/outer/bspline_hull_rankine.cpp
  src/core/outer/exact_outer_flow.cpp
  src/core/outer/hull_hydrodynamics.cpp
  src/core/outer/hydrodynamic_coefficients.cpp
  src/core/outer/outer_flow.cpp
  src/core/outer/outer_flow_config.cpp
  src/core/outer/slow_position.cpp
  src/core/simulation/ballast_control.cpp
  src/core/simulation/pump_schedule.cpp
  src/core/simulation/scenario_config.cpp
  src/core/simulation/vessel_params.cpp
  src/core/simulation/vessel_simulation.cpp
  src/core/tank/damping_calibration.cpp
  src/core/tank/linear_sloshing.cpp
  src/core/tank/prescribed_tank_simulation.cpp
  src/core/tank/reduced_tank_model.cpp
  src/core/tank/tank_config.cpp
  src/core/tank/tank_fallback.cpp
  src/core/tank/tank_flow.cpp
  src/core/tank/tank_flow_stage.cpp
  src/core/waves/incident_wave_field.cpp
  src/core/waves/sea_state.cpp
  src/core/waves/sea_state_params.cpp
  src/core/waves/wave_spectrum.cpp)
target_include_directories(svs_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(svs_core SYSTEM PUBLIC ${CERF_INCLUDE_DIR})
target_link_libraries(svs_core PUBLIC Eigen3::Eigen TBB::tbb ${CERF_LIBRARY})
target_compile_options(svs_core PRIVATE ${SVS_WARNINGS})
set_target_properties(svs_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The wave-kinematics loop calls glibc's vector sin/exp (libmvec), which math.h declares only
# under -ffast-math; -fopenmp-simd honours its `omp simd` (no OpenMP runtime). The loop is a
# plain sum of products, so fast-math's reassociation changes results only at rounding level.
set_source_files_properties(src/core/waves/incident_wave_field.cpp PROPERTIES
  COMPILE_OPTIONS "-ffast-math;-fopenmp-simd")

# Scenario files: a YAML document (a file, or the node's parameters as one tree) read through
# the core's ParamSource. Shared by the runner and the node.
add_library(svs_config src/config/yaml_param_source.cpp)
target_link_libraries(svs_config PUBLIC svs_core yaml-cpp)
target_compile_options(svs_config PRIVATE ${SVS_WARNINGS})
set_target_properties(svs_config PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Offline tooling: the command-line runner, sweeps and coefficient tables (no ROS).
add_library(svs_tools
  src/tools/hydro_table.cpp
  src/tools/scenario_run.cpp
  src/tools/sweep.cpp
  src/tools/time_series.cpp)
find_package(Threads REQUIRED)
target_link_libraries(svs_tools PUBLIC svs_config nlohmann_json::nlohmann_json CLI11::CLI11
  Threads::Threads)
target_compile_options(svs_tools PRIVATE ${SVS_WARNINGS})

add_executable(vessel_sim src/tools/vessel_sim_main.cpp)
target_link_libraries(vessel_sim PRIVATE svs_tools)
target_compile_options(vessel_sim PRIVATE ${SVS_WARNINGS})

# ---------------------------------------------------------------------------------------------
# ROS layer: parameters -> core config, core -> messages. No physics here.
add_library(svs_ros
  src/ros/ros_param_source.cpp
  src/ros/sea_state_conversions.cpp
  src/ros/vessel_markers.cpp
  src/ros/vessel_sim_node.cpp)
target_include_directories(svs_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(svs_ros PUBLIC svs_config ${catkin_LIBRARIES})
target_compile_options(svs_ros PRIVATE ${SVS_WARNINGS})
add_dependencies(svs_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(vessel_sim_node src/nodes/vessel_sim_node_main.cpp)
target_link_libraries(vessel_sim_node PRIVATE svs_ros)
target_compile_options(vessel_sim_node PRIVATE ${SVS_WARNINGS})

# The command-line runner is also reachable as `rosrun sloshing_vessel_sim vessel_sim`.
set_target_properties(vessel_sim vessel_sim_node PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------------------------
# Benchmarks (not part of the test run). tank_convergence prints accuracy vs cost.
add_executable(tank_convergence bench/tank_convergence.cpp)
target_link_libraries(tank_convergence PRIVATE svs_core)
target_compile_options(tank_convergence PRIVATE ${SVS_WARNINGS})
add_executable(outer_convergence bench/outer_convergence.cpp)
target_link_libraries(outer_convergence PRIVATE svs_core)
target_compile_options(outer_convergence PRIVATE ${SVS_WARNINGS})
if(SVS_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    foreach(bench bench_waves bench_tank bench_bem bench_outer)
      add_executable(${bench} bench/${bench}.cpp)
      target_link_libraries(${bench} PRIVATE svs_core benchmark::benchmark)
      target_compile_options(${bench} PRIVATE ${SVS_WARNINGS})
    endforeach()
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Tests: gtest for the core (links svs_core only), gtest for the tools, rostest for the node.
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core
    test/core/test_bspline_curve.cpp
    test/core/test_bspline_hull_rankine.cpp
    test/core/test_coupled_simulation.cpp
    test/core/test_exact_outer_flow.cpp
    test/core/test_hull_hydrodynamics.cpp
    test/core/test_hydrostatics.cpp
    test/core/test_linear_sloshing.cpp
    test/core/test_outer_flow.cpp
    test/core/test_record_statistics.cpp
    test/core/test_reduced_tank_model.cpp
    test/core/test_sea_state.cpp
    test/core/test_tank_flow.cpp
    test/core/test_transient_green_function.cpp
    test/core/test_wave_kinematics.cpp
    test/core/test_wave_spectrum.cpp)
  target_link_libraries(test_core svs_core gtest_main)
  target_compile_options(test_core PRIVATE ${SVS_WARNINGS})

  # Own executable: it interposes malloc to prove the BEM hot path allocates nothing.
  catkin_add_gtest(test_bem test/core/test_laplace_bem.cpp)
  target_link_libraries(test_bem svs_core gtest_main)
  target_compile_options(test_bem PRIVATE ${SVS_WARNINGS})

  catkin_add_gtest(test_tools test/tools/test_scenario_yaml.cpp test/tools/test_vessel_simulation.cpp)
  target_link_libraries(test_tools svs_tools gtest_main)
  target_compile_options(test_tools PRIVATE ${SVS_WARNINGS})
  target_compile_definitions(test_tools PRIVATE
    SVS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SVS_VESSEL_SIM="$<TARGET_FILE:vessel_sim>")

  find_package(rostest REQUIRED)
  add_rostest(test/ros/wave_node.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/bad_config.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/vessel_node.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/sim_node.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/anti_roll_moment.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/anti_roll_tank.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/ballast.test DEPENDENCIES vessel_sim_node)
  add_rostest(test/ros/fallback_node.test DEPENDENCIES vessel_sim_node)
endif()

install(TARGETS vessel_sim vessel_sim_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# Example controller nodes (rospy); their shared module goes next to them.
catkin_install_python(PROGRAMS
  nodes/anti_roll_moment_controller.py
  nodes/anti_roll_tank_controller.py
  nodes/ballast_controller.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodes/vessel_control_common.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
