# sb::sim: the Box2D pitch, robots, ball and referee. Box2D is a private
# dependency: sim/sim.h does not include it.
add_library(sb_sim
  demo.cc
  sim.cc
)
add_library(sb::sim ALIAS sb_sim)
target_link_libraries(sb_sim PUBLIC sb::common PRIVATE box2d::box2d)
