# coarse — leaf layer (plain C++20): macro map, coarse MDPs, Q-learning, exact solver, Fig. 4 sweep.
add_library(uavplan_coarse macro_map.cpp mdp.cpp q_learning.cpp exact.cpp lazy_exact.cpp sweep.cpp
                           coarse.cpp fleet.cpp)
add_library(uavplan::coarse ALIAS uavplan_coarse)
target_include_directories(uavplan_coarse PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavplan_coarse PRIVATE uavplan::util uavplan::warnings)
