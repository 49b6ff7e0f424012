add_library(uavplan_render
  colormap.cpp
  policy_map.cpp
  convergence_plot.cpp
  sweep_plot.cpp
  battery_plot.cpp
  fleet_figures.cpp
  fleet_all.cpp
  coverage_map.cpp
  render_all.cpp
  leg_map.cpp
  mission3d.cpp
  detail/canvas.cpp
  detail/contour.cpp
  detail/figure.cpp
  detail/gl_context.cpp
  detail/scene.cpp)
add_library(uavplan::render ALIAS uavplan_render)
target_include_directories(uavplan_render PUBLIC ${PROJECT_SOURCE_DIR})
# render.hpp includes mission/ and plan/plan.hpp: both are linked PUBLIC.
# Never OpenGL::GL / libGL: glvnd would take every gl call and render black (DEPENDENCIES.md).
target_link_libraries(uavplan_render
  PUBLIC uavplan::mission uavplan::plan uavplan::geometry uavplan::channel
  PRIVATE uavplan::util uavplan::export PkgConfig::OSMESA PkgConfig::CAIRO uavplan::warnings)
